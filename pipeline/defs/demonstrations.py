"""Demonstrations: scripted folding episodes per template and data mode, as LeRobot v2.1 datasets."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import sys
import warnings
from collections import Counter
from pathlib import Path

import dagster as dg

from stages.folding.demos import (
    DEMOS_CODE_VERSION,
    DEMOS_STAGE,
    DemoConfig,
    DemoRequest,
    dataset_folder,
    garment_folders,
    generate_demonstrations,
    template_version_of,
)
from stages.folding.expert import NoiseConfig
from storage import artifact_id

from ..settings import run_or_setting
from .automation import demonstrations_automation
from .checks import DATASET_VALID, DEMO_SUCCESS_RATE, dataset_check, nothing_to_check, spec, success_rate_check
from .outputs import versioned_output
from .partitions import demo_partitions
from .resources import ExecutorResource, SettingsResource, StoreResource


class DemonstrationsConfig(dg.Config):
    """A field left unset takes the project setting of the partition."""

    episodes: int | None = None  # attempts 0..N-1 (seeded; default: the `demonstrations` setting); a re-run makes
    # only those not recorded yet: raise N for more
    noise_miss_probability: float = NoiseConfig.miss_probability  # noised mode: per move, a shifted grasp
    noise_jitter_m: float = NoiseConfig.jitter_m  # noised mode: std of per-step target noise, metres
    width_px: int = 224
    height_px: int = 224
    seed: int | None = None
    workers: int = 1  # spawned processes on this machine (a run launcher spreads partitions over machines)


with warnings.catch_warnings():  # the mapping is marked beta; it is the documented way to read a 1-D upstream
    warnings.simplefilter("ignore", dg.BetaWarning)
    _BY_TEMPLATE = dg.MultiToSingleDimensionPartitionMapping("template")


@dg.asset(
    partitions_def=demo_partitions,
    ins={"garments": dg.AssetIn(partition_mapping=_BY_TEMPLATE)},
    code_version=DEMOS_CODE_VERSION,
    group_name="demonstrations",
    kinds={"lerobot", "parquet"},
    automation_condition=demonstrations_automation,
    check_specs=[
        spec(DATASET_VALID, "demonstrations", "the LeRobot dataset passes validate_dataset", blocking=True),
        spec(DEMO_SUCCESS_RATE, "demonstrations", "share of attempted episodes kept (a warning when low)"),
    ],
)
def demonstrations(
    context: dg.AssetExecutionContext, config: DemonstrationsConfig, store: StoreResource, settings: SettingsResource,
    executor: ExecutorResource, garments: list,
):
    """Scripted keypoint folds of this template's garments (perfect or noised + recovery), rendered from the
    head camera; the kept episodes of a LeRobot v2.1 dataset at ``<data>/datasets/<mode>/<template>/<template
    version>``: one dataset per version of the template, older versions' folders listed as superseded."""
    keys = context.partition_key.keys_by_dimension
    template, mode = keys["template"], keys["mode"]
    artifact_store = store.store()
    garment_rows = artifact_store.manifest("garments").rows(garments)
    folders = garment_folders(artifact_store, garment_rows)
    version = template_version_of(artifact_store, garment_rows)
    root = dataset_folder(artifact_store.root, mode, template, version)
    demo = DemoConfig(
        mode=mode, width_px=config.width_px, height_px=config.height_px,
        noise=NoiseConfig(miss_probability=config.noise_miss_probability, jitter_m=config.noise_jitter_m),
    )  # fmt: skip
    chosen = settings.for_template(template)
    episodes, seed = run_or_setting(config.episodes, chosen.demonstrations), run_or_setting(config.seed, chosen.seed)
    summary = generate_demonstrations(
        root, DemoRequest(folders, episodes, demo, seed, config.workers, executor=executor.executor()), artifact_store,
        progress=sys.stderr.isatty(), partition=context.partition_key, run_id=context.run.run_id,
    )  # fmt: skip
    kept = artifact_store.manifest("demonstrations").read({"dataset_root": str(root.resolve())}).to_pylist()
    ours = {g for g, _ in folders}
    failed = [r for r in artifact_store.manifest("failures").read({"stage": DEMOS_STAGE}).to_pylist()
              if r["parent_ids"][0] in ours and r["partition"] == str(context.partition_key)]  # fmt: skip
    lengths = Counter(10 * (r["length"] // 10) for r in kept)
    older = root.parent.iterdir() if root.parent.is_dir() else []  # the template's earlier versions' datasets
    superseded = sorted(str(p) for p in older if p.is_dir() and p != root)
    metadata = {
        "dataset": dg.MetadataValue.path(str(root)),
        "dagster/row_count": len(kept),
        "attempted_now": summary.attempted,
        "kept_now": summary.kept,
        "success_rate_now": round(summary.success_rate, 3),
        "failed_grasps_recovered_now": summary.failures_recovered,
        "episode_length_histogram": dg.MetadataValue.json({f"{k}-{k + 9}": v for k, v in sorted(lengths.items())}),
        "episodes_per_day_now": round(summary.episodes_per_second * 86400, 1),
        "template_version": version,
        "superseded_datasets": dg.MetadataValue.json(superseded),
        "settings": dg.MetadataValue.json({"episodes": episodes, "seed": seed}),
    }
    if kept:
        metadata["sample_video"] = dg.MetadataValue.path(kept[-1]["video_path"])
        metadata |= _thumbnail(kept[-1]["video_path"])
    ids = [r["id"] for r in kept]
    yield versioned_output(ids, artifact_id("demoset", sorted(ids), {}, None, DEMOS_CODE_VERSION), metadata)
    yield dataset_check(root) if kept else nothing_to_check(DATASET_VALID, "no episode kept yet: no dataset")
    yield success_rate_check(len(kept), len(kept) + len(failed))


def _thumbnail(video_path: str) -> dict:
    """A strip of frames from a sample episode, inline in the asset's metadata."""
    import io

    import numpy as np
    from PIL import Image

    from stages.datasets import decode_video

    from .outputs import thumbnail_markdown

    frames = decode_video(Path(video_path))
    strip = np.concatenate([frames[i] for i in np.linspace(0, len(frames) - 1, 6).astype(int)], axis=1)
    buf = io.BytesIO()
    Image.fromarray(strip).save(buf, format="PNG")
    return {"sample_episode": dg.MetadataValue.md(thumbnail_markdown(buf.getvalue(), width_px=900))}
