"""Garment assets: the template files (external) and the meshes made from them."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import sys

import dagster as dg

from stages.garments.generate import MeshSetRequest, generate_meshes
from stages.garments.mesh import MESH_CODE_VERSION, MeshConfig
from stages.garments.verify import verify_mesh_rows

from ..settings import run_or_setting
from .automation import meshes_automation
from .checks import MESHES_VALID, spec
from .outputs import save_preview, versioned_output
from .partitions import template_partitions
from .resources import SettingsResource, StoreResource, TemplatesResource
from .templates_sync import TEMPLATES_KEY

garment_templates = dg.AssetSpec(
    TEMPLATES_KEY,
    partitions_def=template_partitions,
    group_name="garments",
    kinds={"yaml"},
    description="Editable garment template files (one partition per file), observed by `template_file_sensor`.",
)


class MeshesConfig(dg.Config):
    """Run config of ``garment_meshes``; a field left unset takes the project setting of the partition."""

    count: int | None = None  # garments; default: the `garments` setting
    edge_length_m: float | None = None  # target mesh edge length, metres (the resolution knob)
    seed: int | None = None
    previews: bool = True


@dg.asset(
    partitions_def=template_partitions,
    deps=[garment_templates],
    code_version=MESH_CODE_VERSION,
    group_name="garments",
    kinds={"numpy", "parquet"},
    automation_condition=meshes_automation,
    check_specs=[spec(MESHES_VALID, "garment_meshes", "every mesh passes verify_mesh_rows (open3d manifoldness, "
                      "openings, layers, angles, keypoints)", blocking=True)],
)
def garment_meshes(
    context: dg.AssetExecutionContext, config: MeshesConfig, store: StoreResource, templates: TemplatesResource,
    settings: SettingsResource,
):
    """Two-layer garment meshes sampled from one template: OBJ + arrays + annotations per garment.

    Its value (kept by Dagster's IO manager) is the list of mesh ids, which downstream assets read."""
    artifact_store = store.store()
    chosen = settings.for_template(context.partition_key)
    count, seed = run_or_setting(config.count, chosen.garments), run_or_setting(config.seed, chosen.seed)
    edge_length_m = run_or_setting(config.edge_length_m, chosen.edge_length_m)
    request = MeshSetRequest(
        template_path=templates.path(context.partition_key),
        count=count,
        seed=seed,
        config=MeshConfig(edge_length_m=edge_length_m),
        previews=config.previews,
        partition=context.partition_key,
        run_id=context.run.run_id,
    )
    result = generate_meshes(artifact_store, request, progress=sys.stderr.isatty())  # a bar in a terminal
    rows = result.mesh_rows
    problems = verify_mesh_rows(artifact_store, rows)
    metadata = {
        "template_sha256": result.template_sha256,
        "template_artifact": result.template_row["id"],
        "dagster/row_count": len(rows),
        "valid": len(rows) - len(problems),
        "mean_vertices": round(sum(r["n_vertices"] for r in rows) / len(rows), 1),
        "min_angle_deg": round(min(r["min_angle_deg"] for r in rows), 2),
        "manifest": dg.MetadataValue.path(f"{artifact_store.root}/manifests/meshes"),
        "first_mesh": dg.MetadataValue.path(rows[0]["path"]),
        "settings": dg.MetadataValue.json({"garments": count, "seed": seed, "edge_length_m": edge_length_m}),
    }
    if result.grid_png is not None:
        metadata |= save_preview(artifact_store, "garment_meshes", context.partition_key, result.grid_png)
    check = dg.AssetCheckResult(
        check_name=MESHES_VALID,
        passed=not problems,
        metadata={
            "checked": len(rows),
            "failed": len(problems),
            "problems": dg.MetadataValue.json(dict(list(problems.items())[:20])),
        },
    )
    yield versioned_output([r["id"] for r in rows], result.digest(), metadata)
    yield check
