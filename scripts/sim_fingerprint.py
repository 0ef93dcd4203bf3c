"""Fingerprints of deterministic simulation results, to show a refactor changes nothing.

Runs 10 randomized half folds (five templates x garments 0-1, default SimConfig) and 3 scripted fold episodes
(DEMO_SIM, perfect and noised), and prints one JSON object: name -> sha256 of the result arrays. Run it before
and after a change and compare (``diff``): any difference means the physics or the expert changed.

    python scripts/sim_fingerprint.py > before.json
"""

from __future__ import annotations

import hashlib
import json

import numpy as np

from stages.folding.episode import DEMO_SIM, EpisodeConfig, run_episode
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import garment_seed
from stages.garments.mesh import synthesize_mesh
from stages.garments.template import load_template
from stages.simulation.env import ClothEnv, ResetOptions
from stages.simulation.scripted import half_fold

TEMPLATES = ("hoodie", "trousers", "tshirt_long", "tshirt_short", "vest")


def _digest(*arrays: np.ndarray) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()[:16]


def _garment(name: str, index: int):
    return synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / f"{name}.yaml"), garment_seed(0, index))


def main() -> None:
    out: dict[str, str] = {}
    env = ClothEnv()
    for name in TEMPLATES:
        for index in range(2):
            env.reset(_garment(name, index), 100 + index, ResetOptions(settle_steps=10))
            frames = half_fold(env)
            out[f"half_fold/{name}/{index}"] = _digest(frames[-1].vertices, np.float64(len(frames)))
    demo_env = ClothEnv(DEMO_SIM)
    for name, mode, seed in (("tshirt_short", "perfect", 11), ("trousers", "noised", 12), ("vest", "noised", 13)):
        episode = run_episode(demo_env, _garment(name, 0), seed, EpisodeConfig(mode=mode))
        out[f"episode/{name}/{mode}"] = _digest(
            episode.states, episode.actions, episode.stages, episode.weights, episode.final_vertices
        )
    print(json.dumps(out, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
