"""Explicit, versioned Arrow schemas shared by storage and the pipeline stages."""
