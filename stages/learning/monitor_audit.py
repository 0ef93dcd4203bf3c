"""Are the keypoint monitor's verdicts right? Each policy grasp of a KG-DAgger episode, the monitor's verdict
against the simulator's ground truth.

The simulator attaches the vertices inside the jaws when a gripper closes and keeps exactly those until it opens
(nothing slips), so what a grasp holds is known. A policy grasp is **truly good** when the gripper, still closed
when the monitor's watch ended (after the lift or carry), holds a vertex of the keypoint the monitor judged it
by, or one within ``radius_m`` of it along the rest mesh's edges (a flat, unstretched garment: the jaws took the
corner's cloth, so the corner comes along); otherwise it is **truly bad** (nothing held, cloth held away from the
keypoint, or let go before the watch ended). The confusion matrix counts verdict (good, failed, unjudged) x truth.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass, replace

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from stages.executor import POOL, Executor, fan_out
from stages.folding.demos import episode_seed
from stages.garments.keypoints import DETECTOR_CHANNELS, Category, mirror_name
from stages.garments.mesh import GarmentMesh

from .dagger import EXPERT, DaggerConfig, PolicyGrasp, policy_episode

#: a held vertex this close (along the rest mesh's edges) to the keypoint's vertex holds the keypoint: the expert's
#: own grasps close 2 cm inside a border keypoint (``MotionConfig.inset_m``) with jaws of 2 cm radius, so the cloth
#: they hold lies up to 4 cm from it (2.6-3.8 cm along the edges of a 2.3 cm mesh), and the monitor passes them
REST_RADIUS_M = 0.04
#: the ground truth's radius varied (0: the jaws hold the keypoint's own vertex)
TRUTH_RADII_M = (0.0, 0.02, 0.03, 0.04, 0.06)
GAP_LIMIT_M = 0.5  # rest-mesh distances are searched this far (a farther held vertex: gap reported as infinite)
VERDICTS = ("good", "failed", "unjudged")
TRUTHS = ("good", "bad")


class RestMesh:
    """Distances along the edges of a garment's rest mesh (the flat pattern, before any draping)."""

    def __init__(self, garment: GarmentMesh):
        faces = np.asarray(garment.faces, np.int64)
        a = faces.reshape(-1)
        b = np.roll(faces, -1, axis=1).reshape(-1)
        rest = np.asarray(garment.vertices, float)
        lengths = np.linalg.norm(rest[a] - rest[b], axis=1)
        n = len(rest)
        self.graph = coo_matrix((np.r_[lengths, lengths], (np.r_[a, b], np.r_[b, a])), shape=(n, n)).tocsr()

    def distances(self, sources: Iterable[int], limit_m: float = GAP_LIMIT_M) -> np.ndarray:
        """(V,) the rest-mesh distance from the nearest of ``sources`` to every vertex (inf beyond ``limit_m``)."""
        sources = sorted({int(s) for s in sources})
        if not sources:
            return np.full(self.graph.shape[0], np.inf)
        return np.asarray(dijkstra(self.graph, indices=sources, limit=limit_m, min_only=True), float)

    def gap_m(self, targets: Iterable[int], held: Iterable[int]) -> float:
        """The rest-mesh distance from ``targets`` to the nearest ``held`` vertex (0: one is held; inf: none held)."""
        held = np.asarray(sorted({int(h) for h in held}), np.int64)
        if not len(held):
            return float("inf")
        return float(self.distances(targets)[held].min())


def keypoint_vertices(garment: GarmentMesh, flipped: bool) -> dict[str, tuple[int, ...]]:
    """Keypoint name -> its vertices in an episode that started ``flipped`` (left and right swap, as the env's)."""
    return {n: tuple(garment.keypoint_vertices[mirror_name(n) if flipped else n]) for n in garment.keypoint_vertices}


@dataclass(frozen=True)
class GraspRow:
    """A policy grasp with its ground truth (one row of the audit)."""

    rollout: int
    garment_id: str
    gripper: str
    close_step: int
    end_step: int  # when the watch ended (the verdict, a take-over's reset, the episode's end)
    move_index: int
    target: str
    assigned: bool  # the shadow move's pick (False: the keypoint nearest the jaws)
    verdict: str  # the monitor's: good | failed | unjudged
    took_over: bool
    truth: str  # good | bad (see the module's docstring)
    jaw_to_target_m: float  # jaws to the keypoint when they closed
    jaw_to_target_xy_m: float
    held_at_close: int  # vertices attached
    closed_at_end: bool
    held_at_end: int
    target_held_at_close: bool  # a keypoint vertex held or within radius_m of a held one, at the close
    rest_gap_m: float  # rest-mesh distance from the keypoint to the nearest vertex held at the close (inf: none)
    held_keypoints: tuple[str, ...]  # the category's keypoints held (within radius_m) at the close
    tip_to_target_m: float  # when the watch ended: what the monitor compares with follow_m
    rise_m: float
    travel_xy_m: float


def grasp_row(grasp: PolicyGrasp, rest: RestMesh, keypoints: Mapping[str, tuple[int, ...]], rollout: int = 0,
              garment_id: str = "", radius_m: float = REST_RADIUS_M) -> GraspRow:  # fmt: skip
    """The ground truth of one recorded grasp (``keypoints``: name -> vertices, flip-aware, as the episode's)."""
    gap = rest.gap_m(grasp.target_vertices, grasp.held_at_close)
    at_close = gap <= radius_m
    truth = grasp.closed_at_end and rest.gap_m(grasp.target_vertices, grasp.held_at_end) <= radius_m
    near_held = rest.distances(grasp.held_at_close, radius_m)
    held = tuple(n for n, ids in keypoints.items() if np.isfinite(near_held[list(ids)]).any())
    return GraspRow(
        rollout, garment_id, grasp.gripper, grasp.close_step, grasp.end_step, grasp.move_index, grasp.target, grasp.assigned,
        grasp.verdict, grasp.took_over, "good" if truth else "bad", grasp.jaw_to_target_m, grasp.jaw_to_target_xy_m,
        len(grasp.held_at_close), grasp.closed_at_end, len(grasp.held_at_end), bool(at_close), gap, held,
        grasp.tip_to_target_m, grasp.rise_m, grasp.travel_xy_m,
    )  # fmt: skip


def confusion(rows: Iterable[GraspRow]) -> dict[str, dict[str, int]]:
    """verdict -> truth -> count (every verdict and truth present, zeros included)."""
    matrix = {v: dict.fromkeys(TRUTHS, 0) for v in VERDICTS}
    for r in rows:
        matrix[r.verdict][r.truth] += 1
    return matrix


def rates(matrix: Mapping[str, Mapping[str, int]]) -> dict[str, float]:
    """The judged grasps' error rates: ``false_failure_rate`` (truly good grasps the monitor judged failed),
    ``failed_but_good`` (the share of failed verdicts that held their keypoint: needless take-overs),
    ``false_good_rate`` (truly bad grasps judged good) and ``accuracy``."""
    fg, ff = matrix["good"]["good"], matrix["failed"]["good"]
    gb, fb = matrix["good"]["bad"], matrix["failed"]["bad"]

    def share(a: int, b: int) -> float:
        return a / b if b else float("nan")

    return {"false_failure_rate": share(ff, fg + ff), "failed_but_good": share(ff, ff + fb),
            "false_good_rate": share(gb, gb + fb), "accuracy": share(fg + fb, fg + ff + gb + fb)}  # fmt: skip


def truth_sweep(rows: Iterable[GraspRow], radii_m: Iterable[float] = TRUTH_RADII_M) -> list[dict]:
    """The matrix with the ground truth's radius varied: a row is re-judged by its ``rest_gap_m`` (what a closed
    gripper holds does not change until it opens, so that is also its gap when the watch ended)."""
    rows = list(rows)
    out = []
    for radius in radii_m:
        rejudged = [replace(r, truth="good" if r.closed_at_end and r.rest_gap_m <= radius else "bad") for r in rows]
        matrix = confusion(rejudged)
        out.append({"radius_m": radius, "matrix": matrix} | rates(matrix))
    return out


def follow_sweep(rows: Iterable[GraspRow], follow_m: Iterable[float]) -> list[dict]:
    """Grasps judged while still closed, re-judged with another ``follow_m`` (good iff the keypoint was within it
    of the tip at the verdict, which is the monitor's rule for a point keypoint): the matrix each would give."""
    closed = [r for r in rows if r.verdict != "unjudged" and r.closed_at_end]
    out = []
    for f in follow_m:
        matrix = {v: dict.fromkeys(TRUTHS, 0) for v in VERDICTS}
        for r in closed:
            matrix["good" if r.tip_to_target_m <= f else "failed"][r.truth] += 1
        out.append({"follow_m": f, "grasps": len(closed), "matrix": matrix} | rates(matrix))
    return out


# ---- rollouts ------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AuditTask:
    policy_dir: str
    garment_id: str
    garment_dir: str
    seed: int
    rollout: int
    config: DaggerConfig
    radius_m: float = REST_RADIUS_M


def audit_worker(task: AuditTask) -> dict:
    """One DAgger episode of the policy with every policy grasp recorded and given its ground truth."""
    start = time.perf_counter()
    garment, run, distance, success = policy_episode(task.policy_dir, task.garment_id, task.garment_dir, task.seed,
                                                     task.config, audit=True)  # fmt: skip
    episode = run.episode
    rest = RestMesh(garment)
    names = set(DETECTOR_CHANNELS[Category(garment.category)])
    keypoints = {n: v for n, v in keypoint_vertices(garment, episode.flipped).items() if n in names}
    rows = [grasp_row(g, rest, keypoints, task.rollout, task.garment_id, task.radius_m) for g in run.grasps]
    return {"rollout": task.rollout, "garment_id": task.garment_id, "seed": task.seed, "flipped": episode.flipped,
            "ended": run.ended, "steps": episode.length, "expert_steps": int((run.actors == EXPERT).sum()),
            "failures": episode.failures, "distance_m": float(distance), "success": success,
            "grasps": [asdict(r) for r in rows], "seconds": time.perf_counter() - start}  # fmt: skip


def audit_rollouts(policy_dir: str, garments: list[tuple[str, str]], count: int, seed: int = 0, workers: int = 1,
                   config: DaggerConfig | None = None, radius_m: float = REST_RADIUS_M,
                   executor: Executor = POOL) -> list[dict]:  # fmt: skip
    """``count`` audited episodes, as a round draws them: garment i mod len, start ``episode_seed(seed, i)``."""
    config = config or DaggerConfig()
    tasks = [AuditTask(policy_dir, *garments[i % len(garments)], episode_seed(seed, i), i, config, radius_m)
             for i in range(count)]  # fmt: skip
    return list(fan_out(audit_worker, tasks, workers, executor))
