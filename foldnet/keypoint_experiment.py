"""``foldnet experiment keypoints``: the paper's keypoint-detection table at CPU scale, every category, "Ours"
(judged textures) against "w/o filter" (a random texture candidate).

Per category: training images from ``garments`` garments of each of its templates (mesh seed ``seed``), held-out
images from other garments (seed ``test_seed``, never trained on), both made twice, once per judge, from the same
meshes and texture candidates, so the arms differ only in the pick. One detector per category and arm (the two
arms train side by side, a core each), each scored on both arms' held-out images of every template. Every finished
piece (dataset, detector, evaluation) is found again on a re-run, so an interrupted run resumes.
"""

from __future__ import annotations

import json
import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from stages.executor import POOL, Executor, fan_out
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.template import load_template
from stages.keypoints.coco import ANNOTATIONS, template_skeleton
from stages.keypoints.config import PRESETS, CaptureConfig
from stages.keypoints.dataset import DATASET_JSON, DatasetRequest, make_keypoint_dataset
from stages.keypoints.evaluate import METRICS_JSON, OVERLAYS_PNG, evaluate_detector
from storage import ArtifactStore

ARMS = {"heuristic": "Ours", "none": "w/o filter"}  # judge -> the paper's column name
TEMPLATES = ("tshirt_short", "tshirt_long", "vest", "hoodie", "trousers")


@dataclass(frozen=True)
class _TrainTask:
    folders: tuple[str, ...]
    out: str
    preset: str
    steps: int | None
    seed: int


def _train_worker(task: _TrainTask) -> dict:
    """One detector on one core (two train side by side)."""
    from stages.keypoints.train import train_detector

    preset = PRESETS[task.preset]
    updates = {"threads": 1, "seed": task.seed} | ({"steps": task.steps} if task.steps else {})
    out = Path(task.out)
    result = train_detector([Path(f) for f in task.folders], preset.detector, preset.train.model_copy(update=updates),
                            out, resume=out.exists(), progress=False, extra={"preset": task.preset})  # fmt: skip
    return {"steps": result.steps, "images": result.images, "first_loss": result.first_loss,
            "final_loss": result.final_loss, "seconds": result.seconds}  # fmt: skip


def _dataset(store: ArtifactStore, template: str, out: Path, images: int, garments: int, seed: int, judge: str,
             edge_length_m: float | None, workers: int, executor: Executor) -> dict:  # fmt: skip
    """A keypoint dataset, or the one already finished in ``out`` (``dataset.json`` is written last)."""
    from stages.keypoints.artifacts import judged_garments

    if (out / DATASET_JSON).exists():
        return json.loads((out / DATASET_JSON).read_text())
    path = DEFAULT_TEMPLATES_DIR / f"{template}.yaml"
    rows = judged_garments(store, path, garments, seed, judge, edge_length_m)
    request = DatasetRequest([(r["id"], str(store.local_path(r["path"]))) for r in rows], images, CaptureConfig(),
                             seed, workers, template_skeleton(load_template(path)), executor)  # fmt: skip
    make_keypoint_dataset(out, request, progress=True, info={"template": template, "judge": judge})
    return json.loads((out / DATASET_JSON).read_text())


def keypoint_experiment(data: Path, out: Path, templates: tuple[str, ...] = TEMPLATES, train_images: int = 1920,
                        test_images: int = 192, garments: int = 80, test_garments: int = 8, seed: int = 0,
                        test_seed: int = 1_000_000, preset: str = "cpu", steps: int | None = None, workers: int = 2,
                        edge_length_m: float | None = None, executor: Executor = POOL) -> dict:  # fmt: skip
    """Run the experiment into ``data``/experiments/keypoints (datasets, detectors, evaluations) and write
    ``results.json``, ``results.md``, ``comparison.png`` and one overlay grid per category and arm into ``out``.

    ``train_images``, ``test_images``, ``garments`` and ``test_garments`` are per category, split evenly over
    its templates (t-shirts: short and long sleeves)."""
    store = ArtifactStore(data)
    work = Path(data) / "experiments" / "keypoints"
    by_category: dict[str, list[str]] = defaultdict(list)
    for template in templates:
        by_category[load_template(DEFAULT_TEMPLATES_DIR / f"{template}.yaml").category.value].append(template)
    seconds: dict[str, float] = {}
    rows: list[dict] = []
    for category, members in by_category.items():
        n = len(members)
        t0 = time.perf_counter()
        made = {}
        for judge in ARMS:
            for template in members:
                made[("train", judge, template)] = _dataset(store, template, work / template / f"train-{judge}",
                                                            train_images // n, garments // n, seed, judge,
                                                            edge_length_m, workers, executor)  # fmt: skip
                made[("test", judge, template)] = _dataset(store, template, work / template / f"test-{judge}",
                                                           test_images // n, max(1, test_garments // n), test_seed,
                                                           judge, edge_length_m, workers, executor)  # fmt: skip
        trained = set().union(*(set(made[("train", j, t)]["garment_ids"]) for j in ARMS for t in members))
        held_out = set().union(*(set(made[("test", j, t)]["garment_ids"]) for j in ARMS for t in members))
        if trained & held_out:
            raise ValueError(f"{category}: held-out garments {sorted(trained & held_out)} are in the training sets")
        seconds[f"{category}_datasets_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        tasks = [_TrainTask(tuple(str(work / t / f"train-{judge}") for t in members),
                            str(work / "detectors" / f"{category}-{judge}"), preset, steps, seed) for judge in ARMS]
        training = dict(zip(ARMS, fan_out(_train_worker, tasks, min(workers, len(tasks)), executor)))
        seconds[f"{category}_training_s"] = time.perf_counter() - t0
        for judge, arm in ARMS.items():
            for test_judge in ARMS:
                for template in members:
                    folder = work / "evaluations" / f"{category}-{judge}" / f"on-{template}-{test_judge}"
                    if not (folder / METRICS_JSON).exists():
                        evaluate_detector(work / "detectors" / f"{category}-{judge}",
                                          work / template / f"test-{test_judge}" / ANNOTATIONS, folder)  # fmt: skip
                    metrics = json.loads((folder / METRICS_JSON).read_text())
                    rows.append({"category": category, "template": template, "arm": arm, "judge": judge,
                                 "test_judge": test_judge, "folder": str(folder),
                                 "train_images": sum(made[("train", judge, t)]["images"] for t in members),
                                 "train_garments": sum(len(made[("train", judge, t)]["garment_ids"]) for t in members),
                                 "training": training[judge]} | {k: metrics[k] for k in (
                                     "images", "visible_keypoints", "map_4_8", "ap_px", "akd_px", "miss_rate",
                                     "pck_px", "ms_per_image", "per_channel")})  # fmt: skip
        _write(out, rows, seconds, preset, steps)
    return {"rows": rows, "seconds": seconds}


def _write(out: Path, rows: list[dict], seconds: dict, preset: str, steps: int | None) -> None:
    """Results so far (rewritten after each category): JSON, the table, the chart, the overlay grids."""
    import cv2

    out.mkdir(parents=True, exist_ok=True)
    result = {"experiment": "keypoints", "preset": preset, "steps": steps or PRESETS[preset].train.steps,
              "rows": [{k: v for k, v in r.items() if k not in ("per_channel", "folder")} for r in rows],
              "seconds": seconds}  # fmt: skip
    (out / "results.json").write_text(json.dumps(result, indent=1, default=lambda v: None))
    (out / "results.md").write_text(results_table(rows))
    plot_results(rows, out / "comparison.png")
    for r in rows:
        if r["test_judge"] == "heuristic" and (Path(r["folder"]) / OVERLAYS_PNG).exists():
            image = cv2.imread(str(Path(r["folder"]) / OVERLAYS_PNG))
            image = cv2.resize(image, (image.shape[1] * 2 // 3, image.shape[0] * 2 // 3), interpolation=cv2.INTER_AREA)
            cv2.imwrite(str(out / f"overlays-{r['template']}-{r['judge']}.jpg"), image, [cv2.IMWRITE_JPEG_QUALITY, 85])


def results_table(rows: list[dict]) -> str:
    """One line per held-out template and test set: mAP_{4,8} and AKD of both arms side by side."""
    lines = [("| held-out template | held-out textures | images | mAP_4,8 Ours (%) | mAP_4,8 w/o filter (%) | "
              "AKD Ours (px) | AKD w/o filter (px) | PCK_8 Ours (%) | PCK_8 w/o filter (%) |"),
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    cells = {(r["template"], r["test_judge"], r["arm"]): r for r in rows}
    for template, test_judge in dict.fromkeys((r["template"], r["test_judge"]) for r in rows):
        ours, plain = cells.get((template, test_judge, "Ours")), cells.get((template, test_judge, "w/o filter"))
        if ours is None or plain is None:
            continue
        lines.append(f"| {template} | {ARMS[test_judge]} | {ours['images']} | {100 * ours['map_4_8']:.1f} | "
                     f"{100 * plain['map_4_8']:.1f} | {ours['akd_px']:.1f} | {plain['akd_px']:.1f} | "
                     f"{100 * ours['pck_px']['8.0']:.1f} | {100 * plain['pck_px']['8.0']:.1f} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def plot_results(rows: list[dict], path: Path) -> None:
    """mAP_{4,8} and AKD per held-out template, both arms, on the judged held-out textures."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    shown = [r for r in rows if r["test_judge"] == "heuristic"]
    templates = list(dict.fromkeys(r["template"] for r in shown))
    x = np.arange(len(templates))
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), dpi=100)
    for i, arm in enumerate(ARMS.values()):
        by = {r["template"]: r for r in shown if r["arm"] == arm}
        axes[0].bar(x + 0.4 * i - 0.2, [100 * by[t]["map_4_8"] if t in by else 0 for t in templates], 0.4, label=arm)
        axes[1].bar(x + 0.4 * i - 0.2, [by[t]["akd_px"] if t in by else 0 for t in templates], 0.4, label=arm)
    for ax, label in zip(axes, ("mAP_4,8 (%)", "AKD (px, lower is better)")):
        ax.set_xticks(x, templates)
        ax.set_ylabel(label)
        ax.legend()
    fig.suptitle("cpu-preset detectors on held-out synthetic garments (judged textures, 720x480)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
