"""Scripted simulation runs written to disk: a mesh sequence plus pictures (`foldnet sim`)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from PIL import Image

from stages.garments.mesh import GarmentMesh

from .action import make_action
from .env import ClothEnv, Observation, ResetOptions
from .scripted import PARK, half_fold, move
from .snapshot import snapshot

Motion = Literal["drop", "drag", "fold"]


@dataclass(frozen=True)
class Recording:
    motion: str
    times_s: np.ndarray  # (T,)
    positions: np.ndarray  # (T, V, 3) float32
    grippers: np.ndarray  # (T, 2, 3) tip positions


def record(env: ClothEnv, garment: GarmentMesh, motion: Motion, seed: int, steps: int = 40) -> Recording:
    """drop: a randomized drop settling for ``steps`` steps; drag: a corner dragged 20 cm across the table from
    the flat state; fold: a half fold from the flat state."""
    frames: list[Observation] = []
    if motion == "drop":
        frames.append(env.reset(garment, seed, ResetOptions(settle_steps=0, drags=(0, 0))))
        frames += [env.step(make_action(PARK, False, PARK, False)) for _ in range(steps)]
    else:
        frames.append(env.reset(garment, seed, ResetOptions(perfect=True, settle_steps=5)))
        if motion == "fold":
            frames += half_fold(env)
        elif motion == "drag":
            corner = next(iter(env.keypoints().values())) * (1, 1, 0) + (0, 0, 0.002)
            frames += move(env, corner, False, PARK, False)
            frames += move(env, corner, True, PARK, False, max_steps=1)
            frames += move(env, corner + (0.2, 0.0, 0.02), True, PARK, False)
            frames += move(env, corner + (0.2, 0.0, 0.02), False, PARK, False, max_steps=1)
            frames += [env.step(make_action(PARK, False, PARK, False)) for _ in range(10)]
        else:
            raise ValueError(f"motion must be drop, drag or fold, not {motion!r}")
    return Recording(
        motion=motion,
        times_s=np.array([f.time_s for f in frames]),
        positions=np.stack([f.vertices for f in frames]).astype(np.float32),
        grippers=np.stack([[f.grippers[g].position for g in ("left", "right")] for f in frames]),
    )


def write_recording(
    recording: Recording, garment: GarmentMesh, out: Path, pictures: int = 6, texture: Image.Image | None = None,
    video_size: tuple[int, int] = (480, 360),
) -> list[Path]:  # fmt: skip
    """``frames.npz`` (positions per frame, faces, times), ``strip.png`` (frames side by side), ``video.mp4``
    (the head camera through the renderer, at the simulation's own frame rate) and ``info.json``."""
    out.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out / "frames.npz", positions=recording.positions, faces=garment.faces,
                        times_s=recording.times_s, grippers=recording.grippers)  # fmt: skip
    picks = np.linspace(0, len(recording.positions) - 1, pictures).round().astype(int)
    shots = [
        snapshot(recording.positions[i], garment.faces, garment.face_layer, 240, grippers=list(recording.grippers[i]))
        for i in picks
    ]
    strip = Image.new("RGB", (shots[0].width, shots[0].height * len(shots)), "white")
    for k, shot in enumerate(shots):
        strip.paste(shot, (0, k * shot.height))
    strip.save(out / "strip.png")
    info = {"motion": recording.motion, "frames": len(recording.times_s), "simulated_s": float(recording.times_s[-1]),
            "template": garment.template, "vertices": int(garment.vertices.shape[0])}  # fmt: skip
    (out / "info.json").write_text(json.dumps(info, indent=1))
    _write_video(recording, garment, out / "video.mp4", texture, video_size)
    return [out / "frames.npz", out / "strip.png", out / "video.mp4", out / "info.json"]


def _write_video(recording: Recording, garment: GarmentMesh, path: Path, texture, size: tuple[int, int]) -> None:
    from stages.datasets import encode_video
    from stages.rendering import GripperPose, Renderer, head_camera

    fps = round(1.0 / float(np.median(np.diff(recording.times_s)))) if len(recording.times_s) > 1 else 20
    with Renderer(head_camera(*size)) as renderer:
        renderer.set_garment(garment, texture)
        frames = [
            renderer.render(x, [GripperPose(tuple(g)) for g in tips], depth=False, mask=False).rgb
            for x, tips in zip(recording.positions, recording.grippers)
        ]
    encode_video(np.stack(frames), path, fps)
