"""The ``foldnet`` command: a thin layer that parses arguments and calls stages or Dagster."""
