"""Garment templates and two-layer mesh synthesis."""

from pathlib import Path

DEFAULT_TEMPLATES_DIR = Path(__file__).parent / "templates"
