"""The monitor audit: a policy grasp's ground truth from what the simulator attached (the keypoint's vertex held,
or one within 2 cm of it on the rest mesh), set against the monitor's verdict in a confusion matrix."""

from types import SimpleNamespace

import numpy as np
import pytest

from stages.learning.dagger import PolicyGrasp, run_dagger_episode
from stages.learning.monitor_audit import (
    REST_RADIUS_M,
    RestMesh,
    confusion,
    follow_sweep,
    grasp_row,
    keypoint_vertices,
    rates,
    truth_sweep,
)
from tests.learning.test_dagger import CONFIG, ScriptedPolicy, env, vest  # noqa: F401 (fixtures)


def strip_mesh(n: int = 11, spacing_m: float = 0.01) -> SimpleNamespace:
    """A 10 cm x 1 cm strip of triangles along x (what the audit reads of a garment), keypoint ``corner`` at x = 0
    (vertex 0)."""
    xs = np.arange(n) * spacing_m
    vertices = np.concatenate([np.c_[xs, np.zeros(n), np.zeros(n)], np.c_[xs, np.full(n, spacing_m), np.zeros(n)]])
    faces = [f for i in range(n - 1) for f in ((i, i + 1, n + i), (i + 1, n + i + 1, n + i))]
    return SimpleNamespace(vertices=vertices, faces=np.asarray(faces), keypoint_vertices={"corner": (0,)})


def grasp(held: tuple[int, ...], verdict: str, closed_at_end: bool = True) -> PolicyGrasp:
    return PolicyGrasp("left", 0, 0, "corner", True, (0,), 0.0, 0.0, held, verdict, verdict == "failed", 5,
                       closed_at_end, held if closed_at_end else (), 0.01, 0.02, 0.0)  # fmt: skip


def test_a_grasp_holding_the_keypoint_is_good_one_holding_cloth_far_away_is_bad_and_the_matrix_counts_them():
    mesh = strip_mesh()
    rest = RestMesh(mesh)
    keypoints = keypoint_vertices(mesh, flipped=False)
    assert rest.gap_m((0,), (3,)) == pytest.approx(0.03) and rest.gap_m((0,), ()) == np.inf
    rows = [grasp_row(g, rest, keypoints) for g in (
        grasp((0, 1), "good"),  # holds the keypoint's vertex
        grasp((2, 13), "failed"),  # 2 cm along the rest mesh: it comes along
        grasp((6, 7, 8), "failed"),  # 6 cm away: bad
        grasp((6, 7), "good"),  # bad, judged good
        grasp((0,), "failed", closed_at_end=False),  # held, but let go before the watch ended: bad
        grasp((), "unjudged"),  # closed on nothing
    )]  # fmt: skip
    assert [r.truth for r in rows] == ["good", "good", "bad", "bad", "bad", "bad"]
    assert [r.target_held_at_close for r in rows] == [True, True, False, False, True, False]
    assert rows[0].held_keypoints == ("corner",) and rows[2].held_keypoints == ()
    assert rows[2].rest_gap_m == pytest.approx(0.06)
    matrix = confusion(rows)
    assert matrix == {"good": {"good": 1, "bad": 1}, "failed": {"good": 1, "bad": 2}, "unjudged": {"good": 0, "bad": 1}}
    r = rates(matrix)
    assert r["false_failure_rate"] == pytest.approx(1 / 2) and r["failed_but_good"] == pytest.approx(1 / 3)
    assert r["false_good_rate"] == pytest.approx(1 / 3) and r["accuracy"] == pytest.approx(3 / 5)
    # the truth's radius varied: 0 wants the keypoint's own vertex held, 6 cm takes the grasps 6 cm away too
    strict, loose = truth_sweep(rows, [0.0, 0.06])
    assert strict["matrix"]["good"] == {"good": 1, "bad": 1} and strict["matrix"]["failed"] == {"good": 0, "bad": 3}
    assert loose["matrix"]["good"] == {"good": 2, "bad": 0} and loose["matrix"]["failed"] == {"good": 2, "bad": 1}
    # re-judged with follow_m: every grasp still closed had its keypoint 1 cm from the tip, so all are judged good
    sweep = follow_sweep(rows, [0.005, 0.02])
    assert sweep[0]["matrix"]["failed"] == {"good": 2, "bad": 2} and sweep[1]["matrix"]["good"] == {"good": 2, "bad": 2}


def test_an_episode_records_each_policy_grasp_with_the_monitors_verdict_and_what_the_simulator_holds(env, vest):  # noqa: F811
    missing = run_dagger_episode(env, vest, 0, ScriptedPolicy(vest, miss_m=np.array([0.07, 0.0, 0.0])), CONFIG,
                                 audit=True)  # fmt: skip
    perfect = run_dagger_episode(env, vest, 0, ScriptedPolicy(vest), CONFIG, audit=True)
    assert run_dagger_episode(env, vest, 0, ScriptedPolicy(vest), CONFIG).grasps == ()  # off: nothing recorded
    rest = RestMesh(vest)

    def rows(run, radius_m=REST_RADIUS_M):
        return [grasp_row(g, rest, keypoint_vertices(vest, run.episode.flipped), radius_m=radius_m) for g in run.grasps]

    missed, other = rows(missing)[:2]  # the first move's two grasps (flat start: fold bottom up), one 7 cm off
    assert missed.verdict == "failed" and missed.took_over and missed.truth == "bad" and missed.assigned
    assert missed.jaw_to_target_xy_m == pytest.approx(0.07, abs=0.015) and missed.rest_gap_m > REST_RADIUS_M
    assert other.gripper != missed.gripper and other.verdict == "unjudged"  # the take-over ended its watch
    assert missing.episode.failures == sum(r.took_over for r in rows(missing)) == 1
    # the expert's grasps in the policy's seat: the monitor passes them, and the simulator holds their keypoints
    # (the radius scaled to this coarse mesh's 4.5 cm edges, twice the simulation scale's)
    good = rows(perfect, radius_m=2 * REST_RADIUS_M)
    assert len(good) == 2 and all(r.verdict == "good" and r.truth == "good" and r.target in r.held_keypoints
                                  and r.jaw_to_target_m < 0.03 for r in good)  # fmt: skip
    assert max(r.rest_gap_m for r in good) < missed.rest_gap_m
    matrix = confusion([missed, other, *good])
    assert matrix["failed"] == {"good": 0, "bad": 1} and matrix["good"] == {"good": 2, "bad": 0}
    assert sum(matrix["unjudged"].values()) == 1
