"""The Taichi cloth simulator: XPBD solver, grippers, initial states and the step API (env)."""

import os

# Taichi prints a banner on import and its arch on init to stdout, where benchmarks write JSON: silence the
# first here (before any module of this package imports taichi); init_taichi sends the second to stderr.
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "false")
