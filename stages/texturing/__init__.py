"""Texture descriptions, texture painting and the judge that picks a garment's texture (paper: Texture Generation, Combining and Filtering)."""
