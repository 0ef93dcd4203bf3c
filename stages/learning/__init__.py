"""Learning from demonstrations: the diffusion policy, its training, and closed-loop evaluation in the simulator."""
