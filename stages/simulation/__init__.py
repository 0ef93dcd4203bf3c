"""Cloth simulation: XPBD in Taichi for two-layer garments, two kinematic grippers, initial states, the env API."""
