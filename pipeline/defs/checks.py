"""Asset checks of every stage: each a function of what the asset just made, yielded by the asset with its output.

Checks run inside the asset's step (declared with ``check_specs``), so every materialization, whoever launches it,
is checked against the same partition it wrote; a failed blocking check stops downstream assets of the same run.
"""
# No `from __future__ import annotations`, like every defs module.

import json
from pathlib import Path

import dagster as dg

from stages.datasets import validate_dataset
from stages.keypoints.coco import HIDDEN, VISIBLE
from stages.learning.evaluate import wilson_interval

MESHES_VALID = "meshes_valid"
TEXTURE_SCORES = "texture_scores_in_range"
DATASET_VALID = "dataset_valid"
DEMO_SUCCESS_RATE = "success_rate"
POLICY_LOADS = "checkpoint_loads"
SUCCESS_INTERVAL = "success_interval"
KEYPOINT_VISIBILITY = "visibility_counts"
COCO_LOADS = "coco_loads"

#: below this share of attempts kept, the scripted expert (or its settings) is suspect: a warning, not an error
MIN_DEMO_SUCCESS_RATE = 0.2
#: a keypoint dataset where fewer labels than this are visible teaches the detector mostly "nothing here"
MIN_VISIBLE_FRACTION = 0.2
JUDGE_SCORE_RANGE = (0.0, 100.0)


def spec(name: str, asset: str, description: str, blocking: bool = False) -> dg.AssetCheckSpec:
    return dg.AssetCheckSpec(name, asset=asset, description=description, blocking=blocking)


def policy_check_spec(asset: str) -> dg.AssetCheckSpec:
    return spec(POLICY_LOADS, asset, "the checkpoint loads and the datasets it trained on exist")


def evaluation_check_spec(asset: str) -> dg.AssetCheckSpec:
    return spec(SUCCESS_INTERVAL, asset, "success rate and 95 % interval match the rollouts on file")


def _result(name: str, problems: list[str], metadata: dict, severity=dg.AssetCheckSeverity.ERROR):
    return dg.AssetCheckResult(
        check_name=name, passed=not problems, severity=severity,
        metadata=metadata | {"problems": dg.MetadataValue.json(problems[:20])},
    )  # fmt: skip


def texture_scores_check(rows: list[dict]) -> dg.AssetCheckResult:
    """Every candidate set has one judge score per candidate, each in [0, 100], and a chosen index among them."""
    lo, hi = JUDGE_SCORE_RANGE
    problems = []
    for r in rows:
        scores = list(r.get("scores") or [])
        if not scores:
            problems.append(f"{r['id']}: no scores")
        elif any(s is None or not lo <= s <= hi for s in scores):
            problems.append(f"{r['id']}: scores {scores} outside [{lo:.0f}, {hi:.0f}]")
        elif not 0 <= r.get("chosen_index", -1) < len(scores):
            problems.append(f"{r['id']}: chosen index {r.get('chosen_index')} of {len(scores)} candidates")
    return _result(TEXTURE_SCORES, problems, {"checked": len(rows)})


def dataset_check(root: Path) -> dg.AssetCheckResult:
    """The LeRobot dataset at ``root`` passes :func:`validate_dataset` (files, schema, indices, videos)."""
    problems = validate_dataset(root) if (root / "meta" / "info.json").is_file() else [f"{root}: no dataset"]
    return _result(DATASET_VALID, list(problems), {"dataset": dg.MetadataValue.path(str(root))})


def nothing_to_check(name: str, why: str) -> dg.AssetCheckResult:
    """A check with nothing to look at this time (no episode kept yet): passed, saying so."""
    return dg.AssetCheckResult(check_name=name, passed=True, metadata={"note": why})


def success_rate_check(kept: int, attempted: int, minimum: float = MIN_DEMO_SUCCESS_RATE) -> dg.AssetCheckResult:
    """The share of the dataset's attempts that were kept; a warning below ``minimum``."""
    rate = kept / attempted if attempted else 0.0
    problems = [] if attempted and rate >= minimum else [f"{kept} of {attempted} attempts kept (< {minimum:.0%})"]
    return _result(DEMO_SUCCESS_RATE, problems, {"kept": kept, "attempted": attempted, "rate": round(rate, 3)},
                   dg.AssetCheckSeverity.WARN)  # fmt: skip


def policy_checkpoint_check(folder: Path) -> dg.AssetCheckResult:
    """The checkpoint loads into a policy, and every dataset it trained on is still there."""
    from stages.learning.checkpoint import load_policy, read_config

    problems = []
    try:
        load_policy(folder)
    except Exception as exc:  # noqa: BLE001 - any failure to load is the finding
        problems.append(f"{folder}: does not load: {type(exc).__name__}: {exc}")
    try:
        datasets = [d["root"] for d in read_config(folder)["datasets"]]
    except (OSError, KeyError, json.JSONDecodeError) as exc:
        datasets, problems = [], [*problems, f"{folder}: no training datasets recorded: {exc}"]
    problems += [f"training dataset {d} is missing" for d in datasets if not (Path(d) / "meta" / "info.json").is_file()]
    return _result(POLICY_LOADS, problems, {"datasets": len(datasets)})


def evaluation_interval_check(row: dict, rollouts_file: Path) -> dg.AssetCheckResult:
    """The recorded success rate and 95 % interval are those of the rollouts on file, with every rollout there."""
    import pyarrow.parquet as pq

    problems = []
    try:
        outcomes = pq.read_table(rollouts_file, columns=["success"]).column("success").to_pylist()
    except (OSError, KeyError) as exc:
        outcomes, problems = [], [f"{rollouts_file}: {exc}"]
    successes = sum(bool(s) for s in outcomes)
    if len(outcomes) != row["rollouts"] or successes != row["successes"]:
        problems.append(f"{successes}/{len(outcomes)} successes on file, {row['successes']}/{row['rollouts']} recorded")
    lo, hi = wilson_interval(successes, len(outcomes))
    if abs(lo - row["success_low_95"]) > 1e-6 or abs(hi - row["success_high_95"]) > 1e-6:
        problems.append(f"interval {row['success_low_95']:.3f}-{row['success_high_95']:.3f} recorded, "
                        f"{lo:.3f}-{hi:.3f} from the rollouts")  # fmt: skip
    if not lo <= row["success_rate"] <= hi:
        problems.append(f"success rate {row['success_rate']:.3f} outside its interval {lo:.3f}-{hi:.3f}")
    return _result(SUCCESS_INTERVAL, problems, {"success_95": f"{lo:.0%}-{hi:.0%}", "rollouts": len(outcomes)})


def _coco(annotations: Path):
    import contextlib
    import io

    from pycocotools.coco import COCO

    with contextlib.redirect_stdout(io.StringIO()):  # pycocotools prints its progress
        return COCO(str(annotations))


def coco_check(annotations: Path) -> dg.AssetCheckResult:
    """pycocotools reads the file, every image it lists exists, and every annotation has its category's keypoints."""
    problems = []
    try:
        coco = _coco(annotations)
    except Exception as exc:  # noqa: BLE001 - whatever pycocotools raises on a broken file is the finding
        return _result(COCO_LOADS, [f"{annotations}: {type(exc).__name__}: {exc}"], {})
    folder = annotations.parent
    problems += [f"image {im['file_name']} is missing" for im in coco.dataset["images"]
                 if not (folder / im["file_name"]).is_file()]  # fmt: skip
    sizes = {c["id"]: len(c["keypoints"]) for c in coco.dataset["categories"]}
    problems += [f"annotation {a['id']}: {len(a['keypoints']) // 3} keypoints, category has {sizes[a['category_id']]}"
                 for a in coco.dataset["annotations"] if len(a["keypoints"]) != 3 * sizes[a["category_id"]]]  # fmt: skip
    return _result(COCO_LOADS, problems, {"images": len(coco.dataset["images"]),
                                           "annotations": len(coco.dataset["annotations"])})  # fmt: skip


def visibility_check(annotations: Path, minimum: float = MIN_VISIBLE_FRACTION) -> dg.AssetCheckResult:
    """Visible / hidden / unlabelled counts per keypoint channel; fails when a channel is never visible or too
    few labels are visible overall."""
    data = json.loads(annotations.read_text())
    names = {c["id"]: c["keypoints"] for c in data["categories"]}
    counts: dict[str, list[int]] = {}  # channel -> [visible, hidden, not labelled]
    for a in data["annotations"]:
        for name, flag in zip(names[a["category_id"]], a["keypoints"][2::3], strict=True):
            counts.setdefault(name, [0, 0, 0])[{VISIBLE: 0, HIDDEN: 1}.get(flag, 2)] += 1
    total = sum(sum(c) for c in counts.values())
    visible = sum(c[0] for c in counts.values()) / total if total else 0.0
    problems = [f"{name} is never visible" for name, c in counts.items() if c[0] == 0]
    if visible < minimum:
        problems.append(f"{visible:.0%} of labels visible (< {minimum:.0%})")
    table = {name: {"visible": v, "hidden": h, "unlabelled": u} for name, (v, h, u) in counts.items()}
    return _result(KEYPOINT_VISIBILITY, problems, {"visible_fraction": round(visible, 3),
                                                    "per_channel": dg.MetadataValue.json(table)})  # fmt: skip
