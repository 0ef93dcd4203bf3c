"""The simulator settings demonstrations run with, in a module of their own so that both the episode runner and
the expert's motion sizes (which must not outrun the grippers) can follow them."""

from __future__ import annotations

from stages.simulation.env import SimConfig

#: 5 Hz control (80 substeps of 2.5 ms), so a fold takes about as many actions as the paper's (~120: 61-126 on
#: average by template; at 10 Hz t-shirts and trousers took 172-236, and trousers ran into the 300-step cut-off),
#: with collision searches as frequent per simulated second as by default.
DEMO_SIM = SimConfig(control_dt_s=0.2, substeps=80, collision_detections=16)
#: how far a gripper tip moves in one control step at most: the speed cap times the control step (metres)
DEMO_REACH_M = DEMO_SIM.grippers.max_speed_m_s * DEMO_SIM.control_dt_s
