"""Synthetic keypoint images: a textured garment deformed in the simulator (the demonstrations' random drop,
drags and flip, then random folds), rendered from randomized cameras in randomized scenes, labelled by
projecting its keypoints and testing them against the render's depth (hidden by the garment itself or by a
gripper, or out of frame: not visible).

:func:`capture_worker` is the unit of work (one garment episode, several states, several views each): a spawned
process keeps one simulator; the renderer is made per episode because the scene (table, background, light) is
part of a renderer.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from stages.garments.io import load_garment
from stages.garments.keypoints import DETECTOR_CHANNELS, Category
from stages.rendering import Background, GripperPose, Light, PinholeCamera, Renderer, Scene, Table, project_points
from stages.simulation.action import GRIPPERS, make_action
from stages.simulation.env import ResetOptions
from stages.texturing.export import load_texture

from .coco import HIDDEN, UNLABELLED, VISIBLE, annotation
from .config import CaptureConfig

_JPEG = [cv2.IMWRITE_JPEG_QUALITY, 95]
_LIFT_M, _SETTLE_STEPS, _STEPS_PER_MOVE = 0.06, 6, 5


def keypoint_flags(camera: PinholeCamera, points_m: np.ndarray, depth_m: np.ndarray,
                   tolerance_m: float) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Pixels (K, 2) and COCO flags (K,) of 3-D keypoints against a rendered depth map: VISIBLE where the depth
    test passes, HIDDEN in frame but behind something rendered (cloth, gripper), UNLABELLED out of frame."""
    projection = project_points(camera, points_m, depth_m, tolerance_m)
    flags = np.where(projection.visible, VISIBLE, np.where(projection.in_frame, HIDDEN, UNLABELLED))
    return projection.pixels, flags.astype(np.int64)


def random_camera(rng: np.random.Generator, centre_m: np.ndarray, config: CaptureConfig) -> PinholeCamera:
    """A camera at a random distance, elevation and azimuth around the garment, aimed near its centre."""
    distance = rng.uniform(*config.camera_distance_m)
    elevation = np.radians(min(rng.uniform(*config.camera_elevation_deg), 85.0))  # look_at needs a horizontal up
    azimuth = rng.uniform(0, 2 * np.pi)
    target = np.asarray(centre_m, float) * (1, 1, 0) + (*rng.uniform(-1, 1, 2) * config.target_jitter_m, 0.0)
    eye = target + distance * np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                                        np.sin(elevation)])  # fmt: skip
    return PinholeCamera.look_at(eye, target, config.width_px, config.height_px, rng.uniform(*config.camera_hfov_deg))


def random_scene(rng: np.random.Generator) -> Scene:
    """Table colour and grain, background, light direction and strength drawn at random."""
    table = Table(colour=tuple(rng.uniform(0.15, 0.85, 3)), grain=float(rng.uniform(0.0, 0.08)),
                  seed=int(rng.integers(1 << 31)))  # fmt: skip
    background = Background(kind="procedural", colour=tuple(rng.uniform(0.05, 0.6, 3)), seed=int(rng.integers(1 << 31)))
    direction = (*rng.uniform(-0.6, 0.6, 2), -1.0)
    light = Light(direction=direction, intensity=float(rng.uniform(0.5, 0.9)), ambient=float(rng.uniform(0.2, 0.45)))
    return Scene(background=background, table=table, light=light)


@dataclass(frozen=True)
class CaptureTask:
    garment_id: str
    garment_dir: str
    seed: int
    first_image_id: int
    images: int  # at most (folds + 1) * views; fewer for the last task of a dataset
    out_dir: str  # images/ and masks/ are written here
    config: CaptureConfig


@dataclass(frozen=True)
class CapturedImage:
    image_id: int
    file_name: str
    mask_file: str
    garment_id: str
    category: str
    state: int  # 0: after the reset; i: after fold i
    view: int
    flipped: bool
    flags: np.ndarray  # (K,) COCO flags
    annotation: dict  # its COCO annotation (keypoints, box, run-length mask): no pixel array travels back
    camera: dict


@dataclass(frozen=True)
class CaptureOutcome:
    task: CaptureTask
    images: list[CapturedImage]
    seconds: float
    sim_seconds: float
    render_seconds: float


class _WorkerContext:
    def __init__(self):
        from stages.simulation.env import ClothEnv, SimConfig

        self.env = ClothEnv(SimConfig())


_CONTEXT: _WorkerContext | None = None


def _fold(env, rng: np.random.Generator) -> None:
    """Grasp a random keypoint with the left gripper, lift it, carry it 10-35 cm towards the garment's centre (or
    anywhere), lay it down and let go: a random fold (the right gripper waits where it is)."""
    obs = env.observe()
    names = sorted(obs.keypoints)
    grasp = obs.keypoints[names[int(rng.integers(len(names)))]].copy()
    centre = obs.vertices.mean(axis=0)
    towards = centre - grasp if rng.random() < 0.7 else np.array([*rng.normal(size=2), 0.0])
    towards[2] = 0.0
    towards /= max(np.linalg.norm(towards), 1e-9)
    place = grasp + rng.uniform(0.1, 0.35) * towards
    place[2] = grasp[2]
    idle = env.grippers["right"].position.copy()
    env.grippers["left"].position = grasp + (0.0, 0.0, 0.005)  # set-up, not an episode: no approach travel
    path = [(grasp, True), (grasp + (0, 0, _LIFT_M), True), (place + (0, 0, _LIFT_M), True),
            (place + (0, 0, 0.01), True), (place + (0, 0, 0.01), False), (place + (0, 0, _LIFT_M), False)]  # fmt: skip
    for target, closed in path:
        for _ in range(_STEPS_PER_MOVE):
            env.step(make_action(target, closed, idle, False))
    for _ in range(_SETTLE_STEPS):
        env.step(make_action(place + (0, 0, _LIFT_M), False, idle, False))


def capture_worker(task: CaptureTask) -> CaptureOutcome:
    """One garment: reset (drop, drags, flip), then views of each state, a random fold between states."""
    global _CONTEXT
    _CONTEXT = _CONTEXT or _WorkerContext()
    env, cfg = _CONTEXT.env, task.config
    start = time.perf_counter()
    rng = np.random.default_rng(np.random.SeedSequence([task.seed, 0x6B70]))
    garment = load_garment(task.garment_dir)
    channels = list(DETECTOR_CHANNELS[Category(garment.category)])
    options = ResetOptions(flip_probability=cfg.flip_probability, drags=cfg.drags)
    camera = random_camera(rng, np.zeros(3), cfg)
    renderer = Renderer(camera, random_scene(rng))
    out, images, sim_s, render_s = Path(task.out_dir), [], 0.0, 0.0
    try:
        renderer.set_garment(garment, load_texture(task.garment_dir))
        t0 = time.perf_counter()
        obs = env.reset(garment, task.seed, options)
        sim_s += time.perf_counter() - t0
        state = 0
        while len(images) < task.images:
            if images and len(images) % cfg.views_per_state == 0:
                t0 = time.perf_counter()
                _fold(env, rng)
                obs = env.observe()
                sim_s += time.perf_counter() - t0
                state += 1
            t0 = time.perf_counter()
            camera = random_camera(rng, obs.vertices.mean(axis=0), cfg)
            shown = rng.random() < cfg.gripper_probability
            grippers = [GripperPose(tuple(env.grippers[g].position), env.grippers[g].closed) for g in GRIPPERS if shown]
            frame = renderer.render(obs.vertices, grippers, camera=camera)
            points = np.array([obs.keypoints[name] for name in channels])
            pixels, flags = keypoint_flags(camera, points, frame.depth_m, cfg.visibility_tolerance_m)
            image_id = task.first_image_id + len(images)
            name = f"{image_id:07d}"
            cv2.imwrite(str(out / "images" / f"{name}.jpg"), cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR), _JPEG)
            cv2.imwrite(str(out / "masks" / f"{name}.png"), frame.mask.astype(np.uint8) * 255)
            images.append(CapturedImage(
                image_id=image_id, file_name=f"images/{name}.jpg", mask_file=f"masks/{name}.png",
                garment_id=task.garment_id, category=garment.category, state=state,
                view=len(images) % cfg.views_per_state, flipped=bool(obs.flipped), flags=flags,
                annotation=annotation(image_id, image_id, garment.category, pixels, flags, frame.mask),
                camera={"K": camera.intrinsics.tolist(), "cam_to_world": camera.cam_to_world.tolist()},
            ))  # fmt: skip
            render_s += time.perf_counter() - t0
    finally:
        renderer.close()
    return CaptureOutcome(task, images, time.perf_counter() - start, sim_s, render_s)
