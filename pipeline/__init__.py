"""The Dagster layer of FoldNet: assets, partitions, resources, checks and automation. Thin by design."""
