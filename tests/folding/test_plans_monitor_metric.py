"""Folding parts without the simulator: plans from keypoints, the grasp monitor, the fold metric."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from stages.folding.metric import FoldMetricConfig, aligned_distance
from stages.folding.expert import FoldingExpert
from stages.folding.monitor import GraspMonitor
from stages.folding.plans import (
    PARK_M, STRATEGIES, At, Canonical, FoldOnto, MotionConfig, Move, _reflect, _rigid_2d, _rotate, assign_grippers, canonical_layout, needed,
    plan_move, strategy_for,
)  # fmt: skip
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.keypoints import DETECTOR_CHANNELS, Category
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.simulation.env import GripperView, Observation

MOTION = MotionConfig()


@pytest.fixture(scope="module")
def tshirt():
    return synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml"), 1, MeshConfig(edge_length_m=0.05))


@pytest.fixture(scope="module")
def trousers():
    return synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / "trousers.yaml"), 1, MeshConfig(edge_length_m=0.05))


def flat_keypoints(garment, flipped=False):
    return {k: np.array([*xy, 0.002]) for k, xy in canonical_layout(garment, flipped).items()}


def test_every_strategy_uses_only_its_categorys_keypoints():
    for name, moves in STRATEGIES.items():
        category = {"tshirt_lr": "tshirt"}.get(name, name)
        names = set(DETECTOR_CHANNELS[Category(category)])
        for move in moves:
            named = list(move.picks) + list(move.watch) + [getattr(t, a) for t in move.targets for a in ("keypoint", "a", "b") if hasattr(t, a)]
            used = {k for name in named for k in name.split("|")}
            assert used <= names, (name, move.name, used - names)
    with pytest.raises(ValueError, match="unknown folding strategy 'origami'"):
        strategy_for("tshirt", "origami")


def test_geometry_helpers():
    np.testing.assert_allclose(_reflect(np.array([-0.4, 0.1, 0.0]), np.array([-0.2, 0, 0]), np.array([-0.2, -1, 0]), None),
                               [0.0, 0.1, 0.0], atol=1e-12)  # fmt: skip
    capped = _reflect(np.array([-0.6, 0.1, 0.0]), np.array([-0.2, 0, 0]), np.array([-0.2, -1, 0]), 0.08)
    np.testing.assert_allclose(capped, [-0.12, 0.1, 0.0], atol=1e-12)
    src = np.array([[0.3, 0.1], [-0.2, 0.4]])
    dst = _rotate(src, 2.5, np.zeros(2)) + (0.1, -0.2)
    angle, shift = _rigid_2d(src, dst)
    np.testing.assert_allclose(_rotate(src, angle, src.mean(axis=0)) + shift, dst, atol=1e-9)


def test_flipped_layout_mirrors_and_swaps_names(tshirt):
    front, back = canonical_layout(tshirt, False), canonical_layout(tshirt, True)
    np.testing.assert_allclose(back["sleeve_left_top"], front["sleeve_right_top"] * (-1, 1), atol=1e-12)
    assert front["sleeve_left_top"][0] < 0 and back["sleeve_left_top"][0] < 0


def test_fold_plan_waypoints(tshirt):
    kp = flat_keypoints(tshirt)
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    for move in STRATEGIES["tshirt"]:
        plan = plan_move(move, kp, grippers, canonical_layout(tshirt, False), MOTION)
        pts = np.array([[w.positions[g] for g in ("left", "right")] for w in plan.waypoints])
        steps = np.linalg.norm(np.diff(pts, axis=0), axis=2)
        assert steps.max() <= MOTION.step_m + 1e-9  # small, smooth actions
        assert (pts[..., 2] >= 0).all()
        phases = [w.phase for w in plan.waypoints]
        assert phases.count("close") == 1 and phases.count("release") == 1 and phases[-1] == "retreat"
        closed = plan.waypoints[plan.close_index].closed
        assert all(closed[g] for g in plan.assignment)
        for g in plan.assignment:  # the release happens at the place point
            release = next(w for w in plan.waypoints if w.phase == "release")
            np.testing.assert_allclose(release.positions[g], plan.place_m[g], atol=1e-9)
    # picks go to grippers by side; the bottom fold's lift follows the carry distance
    bottom = plan_move(STRATEGIES["tshirt"][-1], kp, grippers, canonical_layout(tshirt, False), MOTION)
    assert bottom.assignment == {"left": "waist_left", "right": "waist_right"}
    top = max(w.positions["left"][2] for w in bottom.waypoints if w.phase == "carry")
    distance = np.linalg.norm((bottom.place_m["left"] - bottom.pick_m["left"])[:2])
    assert top == pytest.approx(bottom.pick_m["left"][2] + MOTION.lift_for(distance), abs=0.01)


def test_a_fold_lays_the_grasped_point_inside_the_target_edge_mirrored_like_the_cloth():
    """A pick inset 2 cm inwards from a corner lands inset from its target the way the fold mirrors the cloth
    (inside the target's edge), whether the target is a keypoint or the fold of one point onto another."""
    kp = {"a": np.array([-0.3, 0.0, 0.0]), "b": np.array([0.3, 0.0, 0.0]), "c": np.array([0.0, 0.4, 0.0]),
          "d": np.array([0.0, -0.4, 0.0])}  # fmt: skip
    grippers = {g: PARK_M for g in ("left", "right")}
    for target in (At("b"), FoldOnto("a", "b"), FoldOnto("a|c|d", "b|c|d")):
        plan = plan_move(Move("fold", ("a",), (target,)), kp, grippers, {}, MOTION)
        np.testing.assert_allclose(plan.pick_m["left"][:2], (-0.3 + MOTION.inset_m, 0.0), atol=1e-12)
        np.testing.assert_allclose(plan.place_m["left"][:2], (0.3 - MOTION.inset_m, 0.0), atol=1e-12)
    # FoldOnto: mirrored across the line halfway between the two points, square to them
    plan = plan_move(Move("fold", ("c",), (FoldOnto("d", "c"),)), kp, grippers, {}, MOTION)
    np.testing.assert_allclose(plan.place_m["left"][:2], (0.0, -0.4 + MOTION.inset_m), atol=1e-12)


def test_a_fold_rises_steeply_and_lands_shallowly_at_fold_speed(tshirt):
    """The carry of a fold goes up nearly vertically and comes down onto its place at a shallow angle from
    behind (the hanging cloth is laid down behind the grippers), from its top at no more than fold_step_m per
    step."""
    kp = flat_keypoints(tshirt)
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    plan = plan_move(STRATEGIES["tshirt"][-1], kp, grippers, canonical_layout(tshirt, False), MOTION)
    carry = np.array([w.positions["left"] for w in plan.waypoints if w.phase == "carry"])
    steps = np.linalg.norm(np.diff(carry, axis=0), axis=1)
    top = int(np.argmax(carry[:, 2]))
    assert steps.max() <= MOTION.step_m + 1e-9 and steps[: top - 1].max() > MOTION.fold_step_m  # up at full speed
    assert steps[top + 1 :].max() <= MOTION.fold_step_m + 1e-9  # down at fold speed
    rise, land = carry[1] - carry[0], plan.place_m["left"] - carry[-3]
    assert rise[2] > 2 * np.linalg.norm(rise[:2])  # up, not across
    assert -land[2] < 0.5 * np.linalg.norm(land[:2])  # coming down at under about 27 degrees
    toward = (plan.place_m["left"] - plan.pick_m["left"])[:2]
    assert land[:2] @ toward > 0  # from behind the place, moving on in the carry's direction


def test_aligning_drag_ends_on_the_flat_layout(tshirt):
    layout = canonical_layout(tshirt, False)
    turned = {k: np.array([*_rotate(v[None], 2.0, np.zeros(2))[0] + (0.1, 0.05), 0.002]) for k, v in layout.items()}
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    move = Move("align", ("shoulder_left", "shoulder_right"), (Canonical(), Canonical()), drag=True)
    plan = plan_move(move, turned, grippers, layout, MOTION)
    for g, name in plan.assignment.items():  # each pick lands on its flat-layout place (grasped inset from it)
        assert np.linalg.norm(plan.place_m[g][:2] - layout[name]) <= MOTION.inset_m + 1e-9
    carry = [w for w in plan.waypoints if w.phase == "carry"]
    assert max(w.positions["left"][2] for w in carry) <= max(plan.pick_m["left"][2], 0.01) + MOTION.drag_lift_m + 1e-9


def test_hanging_lift_clears_the_table_and_lays_down_on_the_layout(trousers):
    layout = canonical_layout(trousers, False)
    hang = next(m for m in STRATEGIES["trousers"] if m.name == "hang by the legs")
    flat = {k: np.array([*v, 0.002]) for k, v in layout.items()}
    assert not needed(hang, flat, layout)  # a no-op from the flat start
    twisted = dict(flat, waist_left=flat["waist_left"] + (0.3, -0.2, 0))
    assert needed(hang, twisted, layout)
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    plan = plan_move(hang, twisted, grippers, layout, MOTION)
    pts = np.array([[w.positions[g] for g in ("left", "right")] for w in plan.waypoints])
    assert np.linalg.norm(np.diff(pts, axis=0), axis=2).max() <= MOTION.step_m + 1e-9
    length = max(v[1] for v in layout.values()) - min(v[1] for v in layout.values())
    assert pts[..., 2].max() >= length  # hangs free of the table
    release = next(w for w in plan.waypoints if w.phase == "release")
    for g, name in plan.assignment.items():  # laid down with the picks on their layout places
        np.testing.assert_allclose(release.positions[g], plan.place_m[g], atol=1e-9)
        assert np.linalg.norm(plan.place_m[g][:2] - layout[name]) <= MOTION.inset_m + 1e-9


def _obs(tip, closed, keypoints):
    view = GripperView("left", np.asarray(tip, float), closed, np.zeros(0, np.int64), closed)
    other = GripperView("right", np.array([0, 0, 0.35]), False, np.zeros(0, np.int64), False)
    points = {k: np.asarray(v, float) for k, v in keypoints.items()}
    return Observation(0.0, np.zeros((1, 3)), points, {"left": view, "right": other}, False)


def _judge(target, at_close, tip, closed, now):
    """(good, failed, still armed) for one grasp at (0.1, 0, 0.006), closed with the keypoints ``at_close``."""
    monitor = GraspMonitor()
    monitor.arm({"left": target}, {"left": np.array([0.1, 0.0, 0.006])}, at_close)
    good, failed = monitor.check(_obs(tip, closed, now))
    return good, failed, monitor.armed


@pytest.mark.parametrize(
    "tip, closed, keypoint, expected",
    [
        ((0.1, 0.0, 0.05), True, (0.1, 0.0, 0.04), "good"),  # risen, the keypoint came along
        ((0.1, 0.0, 0.06), True, (0.1, 0.05, 0.02), "failed"),  # ...hanging 6 cm off: grasped too far from it
        ((0.1, 0.0, 0.05), True, (0.1, 0.0, 0.002), "failed"),  # risen, the keypoint stayed on the table
        ((0.1, 0.0, 0.01), True, (0.1, 0.0, 0.002), None),  # not risen enough to judge yet
        ((0.1, 0.0, 0.006), False, (0.1, 0.0, 0.002), "failed"),  # opened again
        ((0.2, 0.0, 0.006), True, (0.2, 0.01, 0.002), "good"),  # dragged across the table, not risen: came along
        ((0.2, 0.0, 0.006), True, (0.1, 0.0, 0.002), "failed"),  # ...left behind
        ((0.15, 0.0, 0.006), True, (0.1, 0.0, 0.002), None),  # not carried far enough to judge yet
    ],
)
def test_monitor_judges_grasps_from_keypoints_and_gripper_state(tip, closed, keypoint, expected):
    good, failed, armed = _judge("waist_left", {"waist_left": (0.1, 0.0, 0.002)}, tip, closed, {"waist_left": keypoint})
    assert (good, failed) == {"good": (["left"], []), "failed": ([], ["left"]), None: ([], [])}[expected]
    assert armed == (expected is None)


@pytest.mark.parametrize(
    "tip, closed, corners, expected",
    [
        ((0.1, 0.0, 0.08), True, ((0.1, 0.08, 0.0), (0.1, -0.08, 0.0)), None),  # lifted: the corners stay put
        ((0.2, 0.0, 0.08), True, ((0.19, 0.07, 0.0), (0.19, -0.07, 0.0)), "good"),  # carried: dragged along
        ((0.2, 0.0, 0.08), True, ((0.1, 0.08, 0.0), (0.1, -0.08, 0.0)), "failed"),  # ...left behind
        ((0.14, 0.0, 0.02), False, ((0.14, 0.08, 0.0), (0.14, -0.08, 0.0)), "good"),  # a short fold, laid down
        ((0.21, 0.0, 0.02), False, ((0.16, 0.08, 0.0), (0.16, -0.08, 0.0)), "good"),  # ...a fold: drawn along
        ((0.16, 0.0, 0.02), False, ((0.1, 0.08, 0.0), (0.1, -0.08, 0.0)), "failed"),  # ...that left it behind
    ],
)
def test_monitor_judges_a_cuffs_middle_in_the_table_plane(tip, closed, corners, expected):
    """The middle of a cuff (a midpoint of two corners) stays on the table below a gripper lifting the cuff."""
    names = ("sleeve_left_top", "sleeve_left_bottom")
    at_close = {names[0]: (0.1, 0.08, 0.0), names[1]: (0.1, -0.08, 0.0)}
    good, failed, armed = _judge("|".join(names), at_close, tip, closed, dict(zip(names, corners)))
    assert (good, failed) == {"good": (["left"], []), "failed": ([], ["left"]), None: ([], [])}[expected]
    assert armed == (expected is None)


@pytest.mark.parametrize("closed_at, expected", [((0.1, -0.04, 0.002), "good"), ((0.1, 0.0, 0.002), "failed")])
def test_monitor_judges_a_drag_too_short_to_judge_on_its_last_step_closed(closed_at, expected):
    """A 4 cm drag, carried low: the corner came along (or stayed behind) while closed, then sprang back."""
    monitor = GraspMonitor()
    at_close = {"waist_left": (0.1, 0.0, 0.002)}
    monitor.arm({"left": "waist_left"}, {"left": np.array([0.1, 0.0, 0.006])}, at_close)
    assert monitor.check(_obs((0.1, -0.04, 0.006), True, {"waist_left": closed_at})) == ([], [])  # too early
    outcome = monitor.check(_obs((0.1, -0.04, 0.02), False, at_close))
    assert outcome == {"good": (["left"], []), "failed": ([], ["left"])}[expected] and not monitor.armed


def test_the_expert_plans_the_move_it_advanced_to(tshirt):
    """On a flat shirt the aligning moves have nothing to do: the expert advances to the sleeve fold (the move
    the noised mode draws its missed grasp for) and plans that one."""
    expert = FoldingExpert(tshirt, flipped=False)
    obs = _obs((0, 0, 0.35), False, flat_keypoints(tshirt))
    assert expert.advance(obs).name == expert.advance(obs).name == "fold sleeves in"
    assert expert.start_move(obs).move.name == "fold sleeves in"


def test_monitor_judges_stacked_corners_like_one_corner():
    """Leg corners stacked by a fold (their midpoint is cloth) are judged on the lift, in 3D."""
    names = ("leg_left_outer", "leg_right_outer")
    at_close = {names[0]: (0.1, 0.01, 0.01), names[1]: (0.1, -0.01, 0.004)}
    lifted = {names[0]: (0.1, 0.01, 0.04), names[1]: (0.1, -0.01, 0.035)}
    assert _judge("|".join(names), at_close, (0.1, 0.0, 0.06), True, lifted)[:2] == (["left"], [])
    assert _judge("|".join(names), at_close, (0.1, 0.0, 0.06), True, at_close)[:2] == ([], ["left"])


def test_metric_is_invariant_to_rigid_motion_and_sensitive_to_a_wrong_fold(tshirt):
    rng = np.random.default_rng(0)
    v = tshirt.vertices
    moved = Rotation.random(random_state=1).apply(v) + rng.normal(size=3)
    assert aligned_distance(moved, v) < 1e-9
    wrong = v.copy()
    top = wrong[:, 1] > 0
    wrong[top, 1] = -wrong[top, 1]  # the top half folded down instead of the bottom up
    wrong[top, 2] += 0.01
    assert aligned_distance(wrong, v) > FoldMetricConfig().threshold_m
    with pytest.raises(ValueError, match="shape"):
        aligned_distance(v[:-1], v)


def test_picks_go_to_grippers_by_side(tshirt):
    kp = flat_keypoints(tshirt)
    bottom = next(m for m in STRATEGIES["tshirt"] if m.name == "fold bottom up")
    assert assign_grippers(bottom, kp) == {"left": "waist_left", "right": "waist_right"}
    swapped = dict(kp, waist_left=kp["waist_right"], waist_right=kp["waist_left"])
    assert assign_grippers(bottom, swapped) == {"left": "waist_right", "right": "waist_left"}
    one = Move("one", ("waist_right",), (Canonical(),))
    assert assign_grippers(one, kp) == {"right": "waist_right"}
    assert assign_grippers(one, swapped) == {"left": "waist_right"}


@pytest.mark.parametrize("category, picks", [("tshirt", ("shoulder_left", "shoulder_right")),
                                             ("trousers", ("leg_left_outer", "leg_right_outer"))])  # fmt: skip
def test_a_garment_turned_beyond_120_degrees_is_hung_first(request, category, picks):
    garment = request.getfixturevalue(category)
    layout = canonical_layout(garment, False)
    flat = flat_keypoints(garment)
    first = STRATEGIES[category][0]
    assert first.hang and first.picks == picks
    for turn_deg, expected in ((0, False), (90, False), (-110, False), (150, True), (-170, True)):
        c, s = np.cos(np.radians(turn_deg)), np.sin(np.radians(turn_deg))
        turned = {k: np.array([c * v[0] - s * v[1] + 0.1, s * v[0] + c * v[1] - 0.05, v[2]]) for k, v in flat.items()}
        assert needed(first, turned, layout) == expected, turn_deg


def test_shoulder_hang_flattens_a_folded_over_tshirt_only(tshirt):
    layout = canonical_layout(tshirt, False)
    flat = flat_keypoints(tshirt)
    hang = next(m for m in STRATEGIES["tshirt"] if m.name == "hang by the shoulders")
    assert hang.picks == ("shoulder_left", "shoulder_right")
    assert not needed(hang, flat, layout)  # a no-op from the flat start
    # the body folded over beyond the shoulders: the waist lies above the shoulders, shoulders in place
    folded = dict(flat)
    for side in ("left", "right"):
        w = flat[f"waist_{side}"]
        folded[f"waist_{side}"] = w + (0, 2 * (flat[f"shoulder_{side}"][1] - w[1]), 0.01)
    assert needed(hang, folded, layout)
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    plan = plan_move(hang, folded, grippers, layout, MOTION)
    pts = np.array([[w.positions[g] for g in ("left", "right")] for w in plan.waypoints])
    length = max(v[1] for v in layout.values()) - min(v[1] for v in layout.values())
    assert pts[..., 2].max() >= length  # hangs free before it is laid down
    # the waist re-align after it is skipped unless the waist is still far off (only after a hang)
    realign = STRATEGIES["tshirt"][STRATEGIES["tshirt"].index(hang) + 1]
    assert realign.picks == ("waist_left", "waist_right") and realign.skip_within_m == hang.skip_within_m
    assert not needed(realign, flat, layout) and needed(realign, folded, layout)



def test_a_fold_leaves_a_pick_that_is_already_in_place_lying(tshirt):
    layout = canonical_layout(tshirt, False)
    flat = flat_keypoints(tshirt)
    sleeves = next(m for m in STRATEGIES["tshirt"] if m.name == "fold sleeves in")
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    assert set(plan_move(sleeves, flat, grippers, layout, MOTION).assignment) == {"left", "right"}
    # the left cuff crumpled inwards, already over the body: only the right sleeve is folded
    crumpled = dict(flat)
    for k in ("sleeve_left_top", "sleeve_left_bottom"):
        crumpled[k] = flat[k] * (0.2, 1, 1)
    plan = plan_move(sleeves, crumpled, grippers, layout, MOTION)
    assert plan.assignment == {"right": "sleeve_right_top|sleeve_right_bottom"}
    assert not any(w.closed["left"] for w in plan.waypoints)  # the left gripper never closes
    np.testing.assert_allclose(plan.waypoints[-1].positions["left"], PARK_M)
    # drags keep both picks (the one in place anchors the turn)
    top = STRATEGIES["tshirt"][0]
    assert set(plan_move(top, dict(flat, shoulder_left=flat["shoulder_left"] + (0.2, 0, 0)), grippers, layout,
                         MOTION).assignment) == {"left", "right"}  # fmt: skip


def test_grasps_close_above_the_cloths_top_surface_within_the_jaws_reach(tshirt):
    layout = canonical_layout(tshirt, False)
    flat = flat_keypoints(tshirt)
    bottom = next(m for m in STRATEGIES["tshirt"] if m.name == "fold bottom up")
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    no_cloth = plan_move(bottom, flat, grippers, layout, MOTION)
    # a stack 1.5 cm thick over the keypoints (a leg or sleeve folded onto them): the tip closes above its top
    corner = no_cloth.pick_m["left"]
    stack = np.array([[corner[0] + 0.005, corner[1], 0.015], [corner[0] + 0.3, corner[1], 0.2]])
    plan = plan_move(bottom, flat, grippers, layout, MOTION, vertices_m=stack)
    assert plan.pick_m["left"][2] == pytest.approx(0.015 + MOTION.grasp_depth_m)
    assert plan.pick_m["right"][2] == pytest.approx(no_cloth.pick_m["right"][2])  # nothing above it: as before
    # a heap far higher than the keypoint: the jaws must still reach the keypoint's layer
    heap = stack * (1, 1, 4)
    plan = plan_move(bottom, flat, grippers, layout, MOTION, vertices_m=heap)
    assert plan.pick_m["left"][2] == pytest.approx(flat["waist_left"][2] + MOTION.max_above_keypoint_m)


def test_the_sleeve_drag_leaves_a_cuff_lying_on_the_body(tshirt):
    """A cuff laid on the body (inside its side line) is where the sleeve fold leaves it; dragging it out pulled the
    body along. A cuff thrown out beyond its place is still dragged back."""
    layout = canonical_layout(tshirt, False)
    flat = flat_keypoints(tshirt)
    grippers = {"left": np.array([0.0, 0.0, 0.35]), "right": np.array([0.0, 0.0, 0.35])}
    align = next(m for m in STRATEGIES["tshirt"] if m.name == "align sleeves")
    body = (flat["armpit_left"] + flat["waist_right"]) / 2  # a point on the body
    on_body = dict(flat, sleeve_left_top=body + (0.02, 0, 0), sleeve_left_bottom=body - (0.02, 0, 0))
    thrown = dict(on_body, sleeve_right_top=flat["sleeve_right_top"] + (0.3, 0, 0),
                  sleeve_right_bottom=flat["sleeve_right_bottom"] + (0.3, 0, 0))  # fmt: skip
    assert not needed(align, on_body, layout)  # the right cuff in place, the left one on the body
    plan = plan_move(align, thrown, grippers, layout, MOTION)
    assert set(plan.assignment.values()) == {"sleeve_right_top|sleeve_right_bottom"}
    both_out = dict(thrown, sleeve_left_top=flat["sleeve_left_top"] - (0.3, 0, 0),
                    sleeve_left_bottom=flat["sleeve_left_bottom"] - (0.3, 0, 0))  # fmt: skip
    assert len(plan_move(align, both_out, grippers, layout, MOTION).assignment) == 2
