"""Partitions shared by the asset groups."""

import dagster as dg

# One partition per template file (its stem); added by the template sensor and by `foldnet demo`.
template_partitions = dg.DynamicPartitionsDefinition(name="template")
