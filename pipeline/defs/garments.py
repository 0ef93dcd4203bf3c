"""Garment assets: the template files (external) and the meshes made from them."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import base64
import io
import sys

import dagster as dg
from PIL import Image

from stages.garments.generate import MeshSetRequest, generate_meshes
from stages.garments.mesh import MESH_CODE_VERSION, MeshConfig
from stages.garments.verify import verify_mesh_rows

from .partitions import template_partitions
from .resources import StoreResource, TemplatesResource
from .templates_sync import TEMPLATES_KEY

garment_templates = dg.AssetSpec(
    TEMPLATES_KEY,
    partitions_def=template_partitions,
    group_name="garments",
    kinds={"yaml"},
    description="Editable garment template files (one partition per file), observed by `template_file_sensor`.",
)

# Re-run a partition when its template's content changes, when the code version changes, or when it is new.
# Plain eager() would also fire on an upstream event whose data version did not change.
meshes_automation = (
    (
        dg.AutomationCondition.newly_missing()
        | dg.AutomationCondition.any_deps_match(dg.AutomationCondition.data_version_changed())
        | dg.AutomationCondition.code_version_changed()
    ).since_last_handled()
    & ~dg.AutomationCondition.any_deps_missing()
    & ~dg.AutomationCondition.any_deps_in_progress()
    & ~dg.AutomationCondition.in_progress()
).with_label("template_content_changed")

MESHES_VALID_CHECK = "meshes_valid"


class MeshesConfig(dg.Config):
    """Run config of ``garment_meshes``."""

    count: int = 100
    edge_length_m: float = MeshConfig.edge_length_m  # target mesh edge length, metres (the resolution knob)
    seed: int = 0
    previews: bool = True


def _thumbnail_markdown(png: bytes, width_px: int = 720) -> str:
    image = Image.open(io.BytesIO(png)).convert("RGB")
    image.thumbnail((width_px, width_px * 4))
    buf = io.BytesIO()
    image.save(buf, format="JPEG", quality=80)
    return f"![preview grid](data:image/jpeg;base64,{base64.b64encode(buf.getvalue()).decode()})"


@dg.asset(
    partitions_def=template_partitions,
    deps=[garment_templates],
    code_version=MESH_CODE_VERSION,
    group_name="garments",
    kinds={"numpy", "parquet"},
    automation_condition=meshes_automation,
    check_specs=[dg.AssetCheckSpec(MESHES_VALID_CHECK, asset="garment_meshes", blocking=True)],
)
def garment_meshes(
    context: dg.AssetExecutionContext, config: MeshesConfig, store: StoreResource, templates: TemplatesResource
) -> dg.MaterializeResult:
    """Two-layer garment meshes sampled from one template: OBJ + arrays + annotations per garment."""
    artifact_store = store.store()
    request = MeshSetRequest(
        template_path=templates.path(context.partition_key),
        count=config.count,
        seed=config.seed,
        config=MeshConfig(edge_length_m=config.edge_length_m),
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
    }
    if result.grid_png is not None:
        grid_path = f"{artifact_store.root}/previews/garment_meshes/{context.partition_key}.png"
        artifact_store.fs.makedirs(grid_path.rsplit("/", 1)[0], exist_ok=True)
        with artifact_store.fs.open(grid_path, "wb") as f:
            f.write(result.grid_png)
        metadata["preview_grid"] = dg.MetadataValue.path(grid_path)
        metadata["preview"] = dg.MetadataValue.md(_thumbnail_markdown(result.grid_png))
    check = dg.AssetCheckResult(
        check_name=MESHES_VALID_CHECK,
        passed=not problems,
        metadata={
            "checked": len(rows),
            "failed": len(problems),
            "problems": dg.MetadataValue.json(dict(list(problems.items())[:20])),
        },
    )
    return dg.MaterializeResult(data_version=dg.DataVersion(result.digest()), metadata=metadata, check_results=[check])
