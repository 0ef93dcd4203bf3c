"""``foldnet experiment keypoints``: the paper's keypoint-detection table at CPU scale, every category, "Ours"
(judged textures) against "w/o filter" (a random texture candidate).

Per category: training images from ``garments`` garments of each of its templates (mesh seed ``seed``), held-out
images from other garments (seed ``test_seed``, never trained on), both made twice, once per judge, from the same
meshes and texture candidates, so the arms differ only in the pick. One detector per category, arm and training
seed (two train side by side, a core each), each scored on both arms' held-out images of every template. Every finished
piece (dataset, detector, evaluation) is found again on a re-run, so an interrupted run resumes.
"""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from stages.executor import POOL, Executor, fan_out
from stages.folding.demos import garment_folders
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.template import load_template
from stages.keypoints.coco import ANNOTATIONS, VISIBLE, template_skeleton
from stages.keypoints.config import PRESETS, CaptureConfig
from stages.keypoints.dataset import DATASET_JSON, DatasetRequest, make_keypoint_dataset
from stages.keypoints.evaluate import IMAGES_JSON, METRICS_JSON, OVERLAYS_PNG, evaluate_detector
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
    """One detector on one core (two train side by side); ``seconds``: the whole run's, resumed ones included."""
    from stages.keypoints.checkpoint import read_config
    from stages.keypoints.train import train_detector

    preset = PRESETS[task.preset]
    updates = {"threads": 1, "seed": task.seed} | ({"steps": task.steps} if task.steps else {})
    out = Path(task.out)
    result = train_detector([Path(f) for f in task.folders], preset.detector, preset.train.model_copy(update=updates),
                            out, resume=out.exists(), progress=False, extra={"preset": task.preset})  # fmt: skip
    return {"steps": result.steps, "images": result.images, "first_loss": result.first_loss,
            "final_loss": result.final_loss, "seconds": read_config(out)["train_seconds"]}  # fmt: skip


def _dataset(store: ArtifactStore, template: str, out: Path, images: int, garments: int, seed: int, judge: str,
             edge_length_m: float | None, workers: int, executor: Executor) -> dict:  # fmt: skip
    """A keypoint dataset, or the one already finished in ``out`` (``dataset.json`` is written last)."""
    from stages.keypoints.artifacts import judged_garments

    if (out / DATASET_JSON).exists():
        return json.loads((out / DATASET_JSON).read_text())
    path = DEFAULT_TEMPLATES_DIR / f"{template}.yaml"
    rows = judged_garments(store, path, garments, seed, judge, edge_length_m)
    request = DatasetRequest(garment_folders(store, rows), images, CaptureConfig(), seed, workers,
                             template_skeleton(load_template(path)), executor)  # fmt: skip
    make_keypoint_dataset(out, request, progress=True, info={"template": template, "judge": judge})
    return json.loads((out / DATASET_JSON).read_text())


def texture_spread(folder: Path, every: int = 24) -> float:
    """Mean over every ``every``-th image (one view per capture episode by default) of the lightness spread (std
    of CIE L*, 0-100) inside the garment's mask: how patterned a dataset's garments look, shading included."""
    import cv2
    import numpy as np

    from stages.keypoints.coco import decode_mask, read_coco
    from stages.keypoints.data import load_rgb

    spreads = []
    for label in read_coco(folder / ANNOTATIONS)[::every]:
        mask = decode_mask(label, folder)
        lab = cv2.cvtColor(load_rgb(folder / label.file_name), cv2.COLOR_RGB2LAB)
        spreads.append(float(lab[..., 0][mask > 0].std()) * 100 / 255)
    return float(np.mean(spreads))


def mirror_swaps(images_json: Path, names: list[str], radius_px: float = 8.0) -> float:
    """Of the visible keypoints of a left/right pair detected more than ``radius_px`` from their label, the share
    whose detection lies within ``radius_px`` of the other side's label (labelled, visible or not): the detector
    found the point but took one side for the other."""
    import numpy as np

    from stages.garments.keypoints import mirror_name

    pairs = [(i, names.index(mirror_name(n))) for i, n in enumerate(names) if mirror_name(n) != n]
    wrong = swapped = 0
    for row in json.loads(Path(images_json).read_text()):
        labels, flags = np.array(row["labels"], float), row["flags"]
        for i, j in pairs:
            if flags[i] != VISIBLE or row["predicted"][i] is None:
                continue
            guess = np.array(row["predicted"][i], float)
            if np.linalg.norm(guess - labels[i]) <= radius_px:
                continue
            wrong += 1
            swapped += bool(flags[j]) and np.linalg.norm(guess - labels[j]) <= radius_px
    return swapped / wrong if wrong else 0.0


def keypoint_experiment(data: Path, out: Path, templates: tuple[str, ...] = TEMPLATES, train_images: int = 1920,
                        test_images: int = 192, garments: int = 80, test_garments: int = 8, seed: int = 0,
                        test_seed: int = 1_000_000, preset: str = "cpu", steps: int | None = None,
                        train_seeds: tuple[int, ...] | None = None, workers: int = 2,
                        edge_length_m: float | None = None, executor: Executor = POOL) -> dict:  # fmt: skip
    """Run the experiment into ``data``/experiments/keypoints (datasets, detectors, evaluations) and write
    ``results.json``, ``results.md``, ``comparison.png`` and one overlay grid per template and arm into ``out``.

    ``train_images``, ``test_images``, ``garments`` and ``test_garments`` are per category, split evenly over
    its templates (t-shirts: short and long sleeves). ``train_seeds`` (default: ``seed``): one detector per arm and
    training seed, on the same images, to show how much of a difference between the arms is training noise."""
    store = ArtifactStore(data)
    work = Path(data) / "experiments" / "keypoints"
    train_seeds = tuple(train_seeds or (seed,))
    by_category: dict[str, list[str]] = defaultdict(list)
    for template in templates:
        by_category[load_template(DEFAULT_TEMPLATES_DIR / f"{template}.yaml").category.value].append(template)
    seconds: dict[str, float] = {}
    rows: list[dict] = []
    for category, members in by_category.items():
        n = len(members)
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
        spreads = {j: float(sum(texture_spread(work / t / f"train-{j}") for t in members) / n) for j in ARMS}
        runs = [(judge, s) for judge in ARMS for s in train_seeds]
        tasks = [_TrainTask(tuple(str(work / t / f"train-{judge}") for t in members),
                            str(work / "detectors" / f"{category}-{judge}-seed{s}"), preset, steps, s)
                 for judge, s in runs]  # fmt: skip
        training = dict(zip(runs, fan_out(_train_worker, tasks, min(workers, len(tasks)), executor)))
        # from the artifacts, so a resumed run reports what the pieces cost, not how fast they were found again
        seconds[f"{category}_images_s"] = sum(d["seconds"] for d in made.values())
        seconds[f"{category}_training_core_s"] = sum(t["seconds"] for t in training.values())
        for (judge, s), task in zip(runs, tasks):
            for test_judge in ARMS:
                for template in members:
                    folder = work / "evaluations" / f"{category}-{judge}-seed{s}" / f"on-{template}-{test_judge}"
                    if not (folder / METRICS_JSON).exists():
                        evaluate_detector(Path(task.out), work / template / f"test-{test_judge}" / ANNOTATIONS, folder)
                    metrics = json.loads((folder / METRICS_JSON).read_text())
                    names = [c["channel"] for c in metrics["per_channel"]]
                    rows.append({"category": category, "template": template, "arm": ARMS[judge], "judge": judge,
                                 "train_seed": s, "test_judge": test_judge, "folder": str(folder),
                                 "train_images": sum(made[("train", judge, t)]["images"] for t in members),
                                 "train_garments": sum(len(made[("train", judge, t)]["garment_ids"]) for t in members),
                                 "train_texture_spread": spreads[judge],
                                 "mirror_swaps_8px": mirror_swaps(folder / IMAGES_JSON, names),
                                 "training": training[(judge, s)]} | {k: metrics[k] for k in (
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
    first_seed = min(r["train_seed"] for r in rows)
    for r in rows:
        if r["test_judge"] == "heuristic" and r["train_seed"] == first_seed and (Path(r["folder"]) / OVERLAYS_PNG).exists():
            image = cv2.imread(str(Path(r["folder"]) / OVERLAYS_PNG))
            image = cv2.resize(image, (image.shape[1] * 2 // 3, image.shape[0] * 2 // 3), interpolation=cv2.INTER_AREA)
            cv2.imwrite(str(out / f"overlays-{r['template']}-{r['judge']}.jpg"), image, [cv2.IMWRITE_JPEG_QUALITY, 85])


def _cells(rows: list[dict]) -> dict[tuple[str, str, str], list[dict]]:
    """(held-out template, held-out textures, arm) -> that cell's rows, one per training seed."""
    cells: dict[tuple[str, str, str], list[dict]] = defaultdict(list)
    for r in rows:
        cells[(r["template"], r["test_judge"], r["arm"])].append(r)
    return cells


def _mean(cell: list[dict], key) -> tuple[float, list[float]]:
    values = [key(r) for r in cell]
    return sum(values) / len(values), values


def results_table(rows: list[dict]) -> str:
    """One line per held-out template and test set: mAP_{4,8}, AKD and PCK_8 of both arms side by side, the mean
    over training seeds with each seed's figure in brackets when there are several."""
    lines = [("| held-out template | held-out textures | images | mAP_4,8 Ours (%) | mAP_4,8 w/o filter (%) | "
              "AKD Ours (px) | AKD w/o filter (px) | PCK_8 Ours (%) | PCK_8 w/o filter (%) |"),
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    cells = _cells(rows)
    metrics = (lambda r: 100 * r["map_4_8"], lambda r: r["akd_px"], lambda r: 100 * r["pck_px"]["8.0"])

    def figure(cell, key) -> str:
        mean, values = _mean(cell, key)
        return f"{mean:.1f}" + (f" ({', '.join(f'{v:.1f}' for v in values)})" if len(values) > 1 else "")

    for template, test_judge in dict.fromkeys((r["template"], r["test_judge"]) for r in rows):
        ours, plain = cells.get((template, test_judge, "Ours")), cells.get((template, test_judge, "w/o filter"))
        if not ours or not plain:
            continue
        figures = " | ".join(f"{figure(ours, key)} | {figure(plain, key)}" for key in metrics)
        lines.append(f"| {template} | {ARMS[test_judge]} | {ours[0]['images']} | {figures} |")
    return "\n".join(lines) + "\n"


def plot_results(rows: list[dict], path: Path) -> None:
    """mAP_{4,8} and AKD per held-out template, both arms, on the judged held-out textures: the mean over
    training seeds, each seed a dot."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    cells = _cells([r for r in rows if r["test_judge"] == "heuristic"])
    templates = list(dict.fromkeys(t for t, _, _ in cells))
    x = np.arange(len(templates))
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), dpi=100)
    for ax, key in zip(axes, (lambda r: 100 * r["map_4_8"], lambda r: r["akd_px"])):
        for i, arm in enumerate(ARMS.values()):
            offset = 0.4 * i - 0.2
            stats = [_mean(cells[(t, "heuristic", arm)], key) if cells.get((t, "heuristic", arm)) else (0.0, [])
                     for t in templates]  # fmt: skip
            ax.bar(x + offset, [m for m, _ in stats], 0.4, label=arm, alpha=0.85)
            for j, (_, values) in enumerate(stats):
                ax.scatter([x[j] + offset] * len(values), values, color="black", s=8, zorder=3)
    for ax, label in zip(axes, ("mAP_4,8 (%)", "AKD (px, lower is better)")):
        ax.set_xticks(x, templates)
        ax.set_ylabel(label)
        ax.legend()
    fig.suptitle("cpu-preset detectors on held-out synthetic garments (judged textures, 720x480); dots: training seeds")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
