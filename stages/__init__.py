"""FoldNet stages: the work itself, plain typed Python with no Dagster import."""
