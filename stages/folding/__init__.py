"""Scripted keypoint folding: strategies, the expert policy, failure monitor and recovery, success metric,
and the episode runner (the worker function any engine calls)."""
