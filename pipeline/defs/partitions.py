"""Partitions shared by the asset groups."""

import dagster as dg

# One partition per template file (its stem); added by the template sensor and by `foldnet demo`.
template_partitions = dg.DynamicPartitionsDefinition(name="template")

# Demonstrations: one dataset per template and data mode (KG-DAgger rounds come as their own partitions later).
demo_modes = dg.StaticPartitionsDefinition(["perfect", "noised"])
demo_partitions = dg.MultiPartitionsDefinition({"template": template_partitions, "mode": demo_modes})
