"""Keypoint-based folding strategies: each a sequence of moves, each move planned from current keypoints.

A move is a pick-and-place for one or both grippers: grasp at keypoints, carry, lay down at targets built
from keypoints (another keypoint, a point reflected across a fold line, or the keypoint's place in the
canonical flat layout for the aligning drag). :func:`plan_move` turns a move into gripper waypoints, one per
control step, so the emitted actions are small, smooth steps (what a learned policy imitates).

Sizes scale with the garment: lift heights follow the carry distance, drag heights and grasp depths follow
the cloth. Names are the simulator's current keypoint names, so a flipped garment (left/right swapped) is
folded the same way as a front-up one.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal, Mapping

import numpy as np

from stages.garments.keypoints import mirror_name
from stages.garments.mesh import GarmentMesh
from stages.simulation.action import GRIPPERS
from stages.simulation.grippers import HOME_M

from .simulator import DEMO_REACH_M

Gripper = Literal["left", "right"]
Phase = Literal["approach", "close", "carry", "release", "retreat"]  # the parts of a move
PARK_M = np.array(HOME_M)
MIDPOINT = "|"  # "a|b" names the point halfway between keypoints a and b (e.g. the middle of a cuff)


def point_of(keypoints: Mapping[str, np.ndarray], name: str) -> np.ndarray:
    """The position of keypoint ``name``, or of the midpoint ``a|b``."""
    return np.mean([np.asarray(keypoints[k], float) for k in name.split(MIDPOINT)], axis=0)


@dataclass(frozen=True)
class At:
    """Lay the grasped point on the current position of ``keypoint``."""

    keypoint: str


@dataclass(frozen=True)
class Reflect:
    """Lay the grasped point on its mirror image across the fold line through keypoints ``a`` and ``b``;
    ``max_past_m`` caps how far past the line it may land (long sleeves stay on the body)."""

    a: str
    b: str
    max_past_m: float | None = None


@dataclass(frozen=True)
class FoldOnto:
    """Lay the grasped point where the fold that lays point ``a`` onto point ``b`` takes it: mirrored across the
    line halfway between them, square to a-b. With ``a`` and ``b`` means of several keypoints (``a|b|c``) the fold
    line does not hang on any one corner, which a crumpled corner would throw off."""

    a: str
    b: str


@dataclass(frozen=True)
class Canonical:
    """Drag the grasped keypoint to where it lies in the flat, centred, unrotated layout."""


Target = At | Reflect | FoldOnto | Canonical


@dataclass(frozen=True)
class Move:
    name: str
    picks: tuple[str, ...]  # keypoints to grasp: one per gripper used (two: bimanual)
    targets: tuple[Target, ...]  # where each pick is laid down
    drag: bool = False  # a drag across the table (low lift, rigid motion of the picked pair) instead of a fold
    skip_within_m: float | None = None  # skipped when every pick (or watched keypoint) is this close to its place
    watch: tuple[str, ...] = ()  # the keypoints ``skip_within_m`` checks instead of the picks
    hang: bool = False  # lift the picked pair until the garment hangs free, then lay it down along the layout
    min_turn_deg: float | None = None  # skipped unless the garment lies turned more than this from its layout
    #: per pick, a line (keypoints a, b): a pick lying on the garment's side of it is left where it lies
    leave_inside: tuple[tuple[str, str], ...] = ()


def _inside(point: np.ndarray, a: np.ndarray, b: np.ndarray, inside: np.ndarray) -> bool:
    """Whether ``point`` lies on the side of the line through ``a`` and ``b`` where ``inside`` lies (table plane)."""
    axis = (b - a)[:2] / max(np.linalg.norm((b - a)[:2]), 1e-9)

    def across(q):
        rel = (q - a)[:2]
        return rel - (rel @ axis) * axis

    return bool(np.dot(across(point), across(inside)) > 0)


def _centre(keypoints: Mapping[str, np.ndarray]) -> np.ndarray:
    """The keypoints' mean: a point on the garment's middle."""
    return np.mean([np.asarray(v, float) for v in keypoints.values()], axis=0)


def carried(move: Move, keypoints: Mapping[str, np.ndarray]) -> Move:
    """``move`` without the picks its ``leave_inside`` lines leave lying (a cuff already on the body)."""
    if not move.leave_inside:
        return move
    centre = _centre(keypoints)
    keep = [
        i for i, (a, b) in enumerate(move.leave_inside)
        if not _inside(point_of(keypoints, move.picks[i]), point_of(keypoints, a), point_of(keypoints, b), centre)
    ]  # fmt: skip
    return replace(move, picks=tuple(move.picks[i] for i in keep), targets=tuple(move.targets[i] for i in keep),
                   leave_inside=())  # fmt: skip


def needed(move: Move, keypoints: Mapping[str, np.ndarray], layout: Mapping[str, np.ndarray]) -> bool:
    """False for an aligning move whose keypoints (the picks, or the watched ones) already lie within
    ``skip_within_m`` of their places in the flat layout, or lie turned no more than ``min_turn_deg`` from them,
    or whose picks its ``leave_inside`` lines all leave lying."""
    move = carried(move, keypoints)
    if not move.picks:
        return False
    names = move.watch or move.picks
    if move.min_turn_deg is not None:
        here = np.array([point_of(keypoints, k)[:2] for k in names])
        angle, _ = _rigid_2d(here, np.array([point_of(layout, k) for k in names]))
        if abs(np.degrees(angle)) <= move.min_turn_deg:
            return False
    if move.skip_within_m is None:
        return True
    gaps = [np.linalg.norm(point_of(keypoints, k)[:2] - point_of(layout, k)) for k in names]
    return max(gaps) > move.skip_within_m


def _align(a: str, b: str, skip_within_m: float = 0.04) -> Move:
    return Move(f"align {a} + {b}", (a, b), (Canonical(), Canonical()), drag=True, skip_within_m=skip_within_m)


_BOTTOM_UP = Move("fold bottom up", ("waist_left", "waist_right"), (At("shoulder_left"), At("shoulder_right")))
_LEFT_TO_RIGHT = Move(
    "fold left onto right", ("shoulder_left", "waist_left"), (At("shoulder_right"), At("waist_right"))
)


def _sleeves(max_past_m: float) -> Move:
    """Each cuff, grasped at its middle, laid over the body across the side line (armpit to waist)."""
    return Move(
        "fold sleeves in", ("sleeve_left_top|sleeve_left_bottom", "sleeve_right_top|sleeve_right_bottom"),
        (Reflect("armpit_left", "waist_left", max_past_m), Reflect("armpit_right", "waist_right", max_past_m)),
    )  # fmt: skip


#: Strategies by name: the paper's t-shirt (sleeves in, bottom up) and T-Shirt-2 (bottom folded left to right),
#: plus one per other category. Each starts by dragging the top, then the bottom corners to their places in the
#: flat layout (rotating and straightening the garment; shirts and trousers turned over 120 degrees are hung
#: first). Long sleeves may land at most 8 cm past the side line.
_ALIGN_TOP = (_align("shoulder_left", "shoulder_right"), _align("waist_left", "waist_right"))
#: Cuffs far from their places after the body is aligned (a sleeve crumpled or thrown across) are dragged out.
_CUFFS = ("sleeve_left_top|sleeve_left_bottom", "sleeve_right_top|sleeve_right_bottom")
#: A cuff lying on the body (inside its side line: a sleeve the hang laid down along the body) is left where the
#: sleeve fold would leave it: dragging it out pulled the body under it along and crumpled the shirt.
_ALIGN_SLEEVES = Move(
    "align sleeves", _CUFFS, (Canonical(), Canonical()), drag=True, skip_within_m=0.15,
    leave_inside=(("armpit_left", "waist_left"), ("armpit_right", "waist_right")),
)


def _hang_by(name: str, picks: tuple[str, str], watch: tuple[str, ...]) -> Move:
    """Lift the garment by ``picks`` until it hangs free and lay it down along the layout: the flattening move
    for a garment the aligning drags could not straighten (twisted, knotted, folded over on itself), done only
    when a ``watch``ed keypoint is still more than 15 cm off its place."""
    return Move(name, picks, (Canonical(), Canonical()), hang=True, skip_within_m=0.15, watch=watch)


#: Trousers whose waist the leg drag pulled away again (twisted, knotted) are lifted by the leg ends until they
#: hang free and laid down along the layout, waist first...
_HANG_BY_LEGS = _hang_by("hang by the legs", ("leg_left_outer", "leg_right_outer"), ("waist_left", "waist_right"))
#: ...and, like t-shirts, trousers lying turned more than 120 degrees are hung first: the waist drag swung them
#: round and twisted them (every failing start of 20 lay turned over 150 degrees)
_HANG_TURNED_TROUSERS = replace(
    _HANG_BY_LEGS, name="hang by the legs (turned)", skip_within_m=None, min_turn_deg=120.0,
    watch=("waist_left", "waist_right", "leg_left_outer", "leg_right_outer"),
)  # fmt: skip
#: T-shirts whose shoulders the waist drag pulled away (the body lay folded over or turned beyond the shoulders),
#: or whose waist is still off, hang by the shoulders and are laid down body last; a waist the lay-down left
#: over 15 cm off (only then: otherwise the hang was not needed) is dragged straight again.
_CORNERS = ("shoulder_left", "shoulder_right", "waist_left", "waist_right")
_HANG_BY_SHOULDERS = _hang_by("hang by the shoulders", ("shoulder_left", "shoulder_right"), _CORNERS)
#: A t-shirt lying turned more than 120 degrees is hung by the shoulders first: the shoulder drag would swing it
#: round on the table, fold its body over and crumple it (every failing start of 40 lay turned over 115 degrees)
_HANG_TURNED = replace(_HANG_BY_SHOULDERS, name="hang by the shoulders (turned)", skip_within_m=None,
                       min_turn_deg=120.0)
_FLATTEN_TOP = (_HANG_BY_SHOULDERS, _align("waist_left", "waist_right", skip_within_m=0.15))

#: The stacked legs fold up in half: the middle of the leg openings onto the middle of the waist...
_LEGS_UP = FoldOnto("leg_left_outer|leg_left_inner|leg_right_outer|leg_right_inner",
                    "waist_left|waist_right|waist_front")
#: ...grasped at the middles of the corner pairs the leg fold stacked (left on right), so that the jaws take both
#: legs where the top one lies a little off
_STACKED_LEG_ENDS = ("leg_left_outer|leg_right_outer", "leg_left_inner|leg_right_inner")

_FLAT_SHIRT = (_HANG_TURNED, *_ALIGN_TOP, *_FLATTEN_TOP, _ALIGN_SLEEVES, _sleeves(0.08))
STRATEGIES: Mapping[str, tuple[Move, ...]] = {
    "tshirt": (*_FLAT_SHIRT, _BOTTOM_UP),
    "tshirt_lr": (*_FLAT_SHIRT, _LEFT_TO_RIGHT),
    "hoodie": (*_FLAT_SHIRT, _BOTTOM_UP),  # a t-shirt's fold (with only the drags: 6 of 12 starts; with it 12 of 12)
    "vest": (*_ALIGN_TOP, _BOTTOM_UP),
    "trousers": (
        _HANG_TURNED_TROUSERS,
        _align("waist_left", "waist_right"),
        _align("leg_left_outer", "leg_right_outer"),
        _HANG_BY_LEGS,
        Move("fold left leg onto right", ("waist_left", "leg_left_outer"), (At("waist_right"), At("leg_right_outer"))),
        Move("fold legs up", _STACKED_LEG_ENDS, (_LEGS_UP, _LEGS_UP)),
    ),
}
DEFAULT_STRATEGY = {"tshirt": "tshirt", "hoodie": "hoodie", "vest": "vest", "trousers": "trousers"}


def strategy_for(category: str, strategy: str | None = None) -> tuple[str, tuple[Move, ...]]:
    name = strategy or DEFAULT_STRATEGY[category]
    if name not in STRATEGIES:
        raise ValueError(f"unknown folding strategy {name!r}; known: {', '.join(STRATEGIES)}")
    return name, STRATEGIES[name]


@dataclass(frozen=True)
class MotionConfig:
    """Sizes of the scripted motions. Lengths in metres; lift heights scale with the carry distance."""

    step_m: float = DEMO_REACH_M  # gripper travel per control step: DEMO_SIM's reach (speed cap x control step)
    fold_step_m: float = 0.05  # ...while a fold comes down from its top (half speed: a fast landing throws the
    # cloth past its place)
    approach_m: float = 0.05  # height above a grasp point from which the gripper descends
    grasp_depth_m: float = 0.004  # tip height above the cloth surface when closing (the jaws reach below)
    inset_m: float = 0.02  # grasp this far inside the garment from a border keypoint, so the jaws close on cloth
    lift_ratio: float = 0.28  # a fold's top height per metre of carry distance
    min_lift_m: float = 0.03
    max_lift_m: float = 0.155
    lay_back_ratio: float = 0.5  # a fold's landing starts this fraction of the carry before the place...
    lay_height_ratio: float = 0.1  # ...at this fraction of the rise's control height: a shallow landing
    drag_lift_m: float = 0.03  # how high the picked points are carried in an aligning drag
    place_m: float = 0.012  # release height above the target's cloth surface
    retreat_m: float = 0.06  # rise after releasing
    hang_clear_m: float = 0.1  # a hanging garment's lowest point above the table
    hang_wait_steps: int = 3  # steps held still while hanging (0.6 s at 5 Hz), for the swing to die down
    surface_radius_m: float = 0.02  # the cloth's top surface under a grasp point: highest vertex this close (jaw radius)
    max_above_keypoint_m: float = 0.02  # ...but the tip at most this far above the keypoint (the jaws reach 2.5 cm below)
    stay_ratio: float = 0.05  # a fold's pick carried less than this x the garment's size is left lying (not grasped)

    def lift_for(self, distance_m: float) -> float:
        return float(np.clip(self.lift_ratio * distance_m, self.min_lift_m, self.max_lift_m))


@dataclass(frozen=True)
class Waypoint:
    """Where both grippers go this step and whether each is closed; ``phase`` names the part of the move."""

    positions: Mapping[str, np.ndarray]
    closed: Mapping[str, bool]
    phase: Phase


@dataclass(frozen=True)
class PlannedMove:
    move: Move
    assignment: Mapping[str, str]  # gripper -> picked keypoint
    pick_m: Mapping[str, np.ndarray]  # gripper -> grasp point
    place_m: Mapping[str, np.ndarray]  # gripper -> release point
    waypoints: list[Waypoint] = field(default_factory=list)

    @property
    def close_index(self) -> int:
        return next(i for i, w in enumerate(self.waypoints) if w.phase == "close")


def canonical_layout(garment: GarmentMesh, flipped: bool) -> dict[str, np.ndarray]:
    """Each current keypoint name's xy in the flat layout the simulator's perfect start uses (centred,
    unrotated); for a flipped garment the layout is mirrored and the names swapped, as in the simulator."""
    centre = garment.vertices[:, :2].mean(axis=0)
    layout = {}
    for name in garment.keypoints_xy:
        source = mirror_name(name) if flipped else name
        x, y = np.asarray(garment.keypoints_xy[source]) - centre
        layout[name] = np.array([-x if flipped else x, y])
    return layout


def _size(layout: Mapping[str, np.ndarray]) -> float:
    """The garment's size: the larger side of its flat layout's bounding box (metres)."""
    xy = np.array([np.asarray(v, float)[:2] for v in layout.values()])
    return float(np.ptp(xy, axis=0).max())


def _surface(vertices_m: np.ndarray, at: np.ndarray, radius_m: float, default: float) -> float:
    """Height of the cloth's top surface within ``radius_m`` of ``at`` (xy); ``default`` where there is none."""
    near = np.linalg.norm(vertices_m[:, :2] - at[:2], axis=1) <= radius_m
    return float(vertices_m[near, 2].max()) if near.any() else default


def _line(steps_from: np.ndarray, to: np.ndarray, step_m: float) -> list[np.ndarray]:
    """Points after ``steps_from`` up to and including ``to``, at most ``step_m`` apart."""
    n = max(1, int(np.ceil(np.linalg.norm(to - steps_from) / step_m)))
    return [steps_from + (to - steps_from) * (i / n) for i in range(1, n + 1)]


def _reflect(
    point: np.ndarray, a: np.ndarray, b: np.ndarray, max_past_m: float | None, inside: np.ndarray | None = None
) -> np.ndarray:
    """``point`` mirrored across the line through ``a`` and ``b``; a point already on the side of ``inside``
    (the garment's middle: folded before, or crumpled inwards) stays where it is."""
    if inside is not None and _inside(point, a, b, inside):
        return point.copy()
    axis = (b - a)[:2] / max(np.linalg.norm((b - a)[:2]), 1e-9)
    rel = point[:2] - a[:2]
    along = rel @ axis * axis
    across = rel - along
    past = np.linalg.norm(across)
    if max_past_m is not None and past > max_past_m:
        across = across * (max_past_m / past)
    out = point.copy()
    out[:2] = a[:2] + along - across
    return out


def _mirror(v: np.ndarray, direction_xy: np.ndarray, across: bool) -> np.ndarray:
    """``v`` mirrored in the table plane: across the line perpendicular to ``direction_xy`` (a fold carrying a
    point along ``direction_xy``), or across a line along ``direction_xy`` (a fold about that line)."""
    n = direction_xy / max(np.linalg.norm(direction_xy), 1e-9)
    along = (v[:2] @ n) * n
    out = np.array(v, float)
    out[:2] = v[:2] - 2 * along if across else 2 * along - v[:2]
    return out


def _rigid_2d(src: np.ndarray, dst: np.ndarray) -> tuple[float, np.ndarray]:
    """Rotation angle and translation of the best 2D rigid motion taking the points ``src`` onto ``dst``."""
    cs, cd = src.mean(axis=0), dst.mean(axis=0)
    h = (src - cs).T @ (dst - cd)
    angle = float(np.arctan2(h[0, 1] - h[1, 0], h[0, 0] + h[1, 1]))
    return angle, cd - cs


def _rotate(points: np.ndarray, angle: float, about: np.ndarray) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return (points - about) @ np.array([[c, s], [-s, c]]) + about


def assign_grippers(move: Move, keypoints: Mapping[str, np.ndarray]) -> dict[str, str]:
    """Gripper -> picked keypoint, by side: of two picks the one with the smaller x goes to the left gripper; a
    single pick goes to the gripper on its side of the table (x <= 0: left)."""
    picks = [point_of(keypoints, k) for k in move.picks]
    if len(picks) == 2:
        order = (0, 1) if picks[0][0] <= picks[1][0] else (1, 0)
        return {GRIPPERS[i]: move.picks[j] for i, j in enumerate(order)}
    return {"left" if picks[0][0] <= 0 else "right": move.picks[0]}


def plan_move(
    move: Move, keypoints: Mapping[str, np.ndarray], grippers_m: Mapping[str, np.ndarray],
    layout: Mapping[str, np.ndarray], motion: MotionConfig = MotionConfig(), pick_offsets_m=None,
    vertices_m: np.ndarray | None = None,
) -> PlannedMove:  # fmt: skip
    """Waypoints for ``move`` from the current keypoints and gripper positions. Picks go to grippers by side
    (smaller x: left); an idle gripper parks. ``pick_offsets_m`` (gripper -> xyz) shifts grasp points: how the
    noised mode makes grasps miss. With the cloth's ``vertices_m`` (what a depth camera sees), a grasp closes
    just above the cloth's top surface at the grasp point, so the jaws take every layer of a folded stack (the
    keypoint may lie in the bottom layer); without, just above the keypoint."""
    move = carried(move, keypoints)
    assignment = assign_grippers(move, keypoints)
    target_of = dict(zip(move.picks, move.targets))
    centre = _centre(keypoints)
    pick, place = {}, {}
    for g, name in assignment.items():
        p = point_of(keypoints, name)
        inward = (centre - p) * (1, 1, 0)
        inset = inward / max(np.linalg.norm(inward), 1e-9) * motion.inset_m
        target = target_of[name]
        # where the grasped point (inset from the keypoint) lands: a fold carries the inset over with it, mirrored
        # like the cloth (so the point lands inside the target's edge, not past it); a drag shifts it along
        if isinstance(target, At):
            q = point_of(keypoints, target.keypoint)
            landed = q + _mirror(inset, (q - p)[:2], across=True)
        elif isinstance(target, Reflect):
            a, b = point_of(keypoints, target.a), point_of(keypoints, target.b)
            q = _reflect(p, a, b, target.max_past_m, centre)
            landed = q + (inset if np.array_equal(q, p) else _mirror(inset, (b - a)[:2], across=False))
        elif isinstance(target, FoldOnto):
            a, b = point_of(keypoints, target.a), point_of(keypoints, target.b)
            q = b + _mirror(p - a, (b - a)[:2], across=True)  # p's offset from a, mirrored, taken to b
            landed = q + _mirror(inset, (b - a)[:2], across=True)
        else:
            q = np.array([*point_of(layout, name), 0.0])
            landed = q + inset
        offset = np.zeros(3) if pick_offsets_m is None else np.asarray(pick_offsets_m.get(g, np.zeros(3)))
        pick[g] = p + inset + offset * (1, 1, 0) + (0, 0, motion.grasp_depth_m)
        if vertices_m is not None:
            top = _surface(vertices_m, pick[g], motion.surface_radius_m, p[2]) + motion.grasp_depth_m
            pick[g][2] = float(np.clip(top, pick[g][2], p[2] + motion.max_above_keypoint_m))
        place[g] = landed * (1, 1, 0) + (0, 0, max(q[2], 0.0) + motion.place_m)
        pick[g][2] = max(pick[g][2], motion.grasp_depth_m)
    if not (move.drag or move.hang) and len(assignment) > 1:
        # a pick that is already where the fold would lay it (a cuff crumpled inwards) is left lying: grasping
        # it would only lift and pinch whatever lies there (often body and sleeve together)
        carry = {g: float(np.linalg.norm((place[g] - pick[g])[:2])) for g in assignment}
        stay = motion.stay_ratio * _size(layout)
        keep = [g for g in assignment if carry[g] >= stay] or [max(carry, key=carry.get)]
        assignment = {g: assignment[g] for g in keep}
        pick, place = {g: pick[g] for g in keep}, {g: place[g] for g in keep}
    active = list(assignment)
    plan = PlannedMove(move, assignment, pick, place)
    build = _Builder(plan, motion, {g: np.asarray(grippers_m[g], float).copy() for g in GRIPPERS})
    up = np.array([0.0, 0.0, motion.approach_m])
    idle = {g: PARK_M for g in GRIPPERS if g not in assignment}
    build.go({**{g: pick[g] + up for g in active}, **idle}, "approach")
    build.go({g: pick[g] for g in active}, "approach")
    build.grip(True, "close")
    if move.hang:
        _hang(build, layout)
    elif move.drag:
        _drag(build)
    else:
        _arc(build)
    build.grip(False, "release")
    build.go({g: place[g] + (0, 0, motion.retreat_m) for g in active}, "retreat")
    return plan


@dataclass
class _Builder:
    """A move's waypoints as they are planned, one per control step: where each gripper is now and whether it is
    closed; ``plan`` holds the move's grippers, picks and places and receives the waypoints."""

    plan: PlannedMove
    motion: MotionConfig
    here: dict[str, np.ndarray]
    closed: dict[str, bool] = field(default_factory=lambda: {g: False for g in GRIPPERS})

    @property
    def active(self) -> list[str]:
        """The grippers the move uses."""
        return list(self.plan.assignment)

    def hold(self, phase: Phase) -> None:
        """A waypoint where the grippers are now."""
        self.plan.waypoints.append(Waypoint({g: self.here[g].copy() for g in GRIPPERS}, dict(self.closed), phase))

    def grip(self, closed: bool, phase: Phase) -> None:
        """Close (or open) the active grippers where they are."""
        for g in self.active:
            self.closed[g] = closed
        self.hold(phase)

    def go(self, targets: Mapping[str, np.ndarray], phase: Phase) -> None:
        """Straight lines to ``targets`` (gripper -> xyz) at ``step_m`` per step, all grippers starting together."""
        paths = {g: _line(self.here[g], targets[g], self.motion.step_m) for g in targets}
        for i in range(max(len(p) for p in paths.values())):
            for g, path in paths.items():
                self.here[g] = path[min(i, len(path) - 1)]
            self.hold(phase)

    def follow(self, paths: Mapping[str, np.ndarray], step_m: float) -> None:
        """Carry waypoints along dense simultaneous paths (gripper -> (N, 3)), resampled by arc length."""
        for point in _by_arc_length(paths, step_m):
            self.here.update(point)
            self.hold("carry")


def _by_arc_length(paths: dict[str, np.ndarray], step_m: float) -> list[dict[str, np.ndarray]]:
    """Resample dense, simultaneous paths (gripper -> (N, 3)) so that no gripper moves more than ``step_m``
    per step, all arriving together; the first dense point (the current position) is dropped."""
    lengths = {
        g: np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))]) for g, p in paths.items()
    }
    n = max(1, int(np.ceil(max(l[-1] for l in lengths.values()) / step_m)))
    out = []
    for i in range(1, n + 1):
        point = {}
        for g, p in paths.items():
            s = lengths[g][-1] * i / n
            point[g] = np.array([np.interp(s, lengths[g], p[:, axis]) for axis in range(3)])
        out.append(point)
    return out


_DENSE = 400  # samples of a carry path before resampling by arc length


def _arc(build: _Builder) -> None:
    """Carry a fold along a cubic Bezier that rises straight up from the pick and comes down onto the place at a
    shallow angle from behind it, the way a towel is laid: the cloth hanging below the grippers is laid down
    behind them instead of buckling under them (a steep landing rolled a trouser leg over outwards). The top
    of the arc is at the lift height, which follows the longest carry; from there down the carry runs at
    ``fold_step_m`` per step, as a fast landing throws the hanging cloth past its place."""
    motion, active, pick, place = build.motion, build.active, build.plan.pick_m, build.plan.place_m
    distance = max(np.linalg.norm((place[g] - pick[g])[:2]) for g in active)
    u = np.linspace(0.0, 1.0, _DENSE)[:, None]
    bernstein = ((1 - u) ** 3, 3 * (1 - u) ** 2 * u, 3 * (1 - u) * u**2, u**3)
    bump = bernstein[1] + motion.lay_height_ratio * bernstein[2]  # the control points' share of the height
    control_m = motion.lift_for(distance) / float(bump.max())  # control height that puts the top at the lift
    paths = {}
    for g in active:
        back = (place[g] - pick[g]) * (1, 1, 0) * motion.lay_back_ratio
        controls = (pick[g], pick[g] + (0, 0, control_m),
                    place[g] - back + (0, 0, motion.lay_height_ratio * control_m), place[g])  # fmt: skip
        paths[g] = sum(b * c for b, c in zip(bernstein, controls))
    top = int(np.argmax(bump))
    build.follow({g: p[: top + 1] for g, p in paths.items()}, motion.step_m)
    build.follow({g: p[top:] for g, p in paths.items()}, motion.fold_step_m)


def _rigid_paths(active, pick, dst_xy: Mapping[str, np.ndarray], z_at) -> dict[str, np.ndarray]:
    """Dense paths moving the picked points onto ``dst_xy`` by an interpolated rigid motion in the table plane
    (rotate and translate together, so the garment turns instead of bunching), at height ``z_at(g, u)``."""
    src = np.array([pick[g][:2] for g in active])
    dst = np.array([dst_xy[g] for g in active])
    angle, shift = _rigid_2d(src, dst) if len(active) == 2 else (0.0, dst[0] - src[0])
    centre = src.mean(axis=0)
    residual = dst - (_rotate(src, angle, centre) + shift)  # what a rigid motion cannot do (stretching flat)
    paths = {g: np.zeros((_DENSE, 3)) for g in active}
    for i, u in enumerate(np.linspace(0.0, 1.0, _DENSE)):
        moved = _rotate(src, angle * u, centre) + shift * u + residual * u
        for k, g in enumerate(active):
            paths[g][i] = (*moved[k], z_at(g, u))
    return paths


def _drag(build: _Builder) -> None:
    """Carry the picked pair low over the table by an interpolated rigid motion, ending on the exact targets."""
    motion, active, pick, place = build.motion, build.active, build.plan.pick_m, build.plan.place_m

    def z_at(g, u):
        return pick[g][2] + (place[g][2] - pick[g][2]) * u + motion.drag_lift_m * np.sin(np.pi * u)

    build.follow(_rigid_paths(active, pick, {g: place[g][:2] for g in active}, z_at), motion.step_m)


def _hang(build: _Builder, layout: Mapping[str, np.ndarray]) -> None:
    """Lift the picked pair (held at their layout spacing) until the garment hangs free of the table, beyond
    its places by the garment's length, then lower it diagonally onto the places so that it lays down flat
    along the layout behind the grippers (twists and knots fall out while it hangs)."""
    motion, active, pick, place = build.motion, build.active, build.plan.pick_m, build.plan.place_m
    ys = np.array([np.asarray(v, float)[1] for v in layout.values()])
    mean_y = float(np.mean([place[g][1] for g in active]))
    # the far side of the layout from the picks: the garment is laid down towards it
    side = -1.0 if mean_y >= float(ys.mean()) else 1.0
    height = float(ys.max() - ys.min()) + motion.hang_clear_m
    above = {g: np.array([place[g][0], place[g][1] + side * height, height]) for g in active}

    def z_at(g, u):
        return pick[g][2] + (height - pick[g][2]) * min(1.0, 2.0 * u)  # rise first, then carry over

    build.follow(_rigid_paths(active, pick, {g: above[g][:2] for g in active}, z_at), motion.step_m)
    for _ in range(motion.hang_wait_steps):
        build.hold("carry")
    u = np.linspace(0.0, 1.0, _DENSE)[:, None]
    build.follow({g: above[g] + (place[g] - above[g]) * u for g in active}, motion.step_m)
