"""Garment templates and two-layer mesh synthesis."""

from pathlib import Path

DEFAULT_TEMPLATES_DIR = Path(__file__).parent / "templates"
#: the environment variable naming another template folder (the CLI and the pipeline read it)
TEMPLATES_ENV = "FOLDNET_TEMPLATES"
