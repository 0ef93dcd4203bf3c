"""Texturing assets: K candidate textures per mesh, scored by the judge, and the textured garments."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import sys

import dagster as dg

from stages.texturing.combine import TexturingConfig
from stages.texturing.generate import TEXTURING_CODE_VERSION, TexturingRequest, make_garments, make_texture_candidates

from ..settings import run_or_setting
from .automation import meshes_automation
from .checks import TEXTURE_SCORES, spec, texture_scores_check
from .outputs import save_preview, versioned_output
from .partitions import template_partitions
from .resources import SettingsResource, StoreResource, TexturingProvidersResource


class TextureCandidatesConfig(dg.Config):
    """A field left unset takes the project setting of the partition."""

    candidates: int | None = None  # K textures per mesh; default: the `texture_candidates` setting
    atlas_px: int = TexturingConfig.atlas_px
    view_width_px: int = TexturingConfig.view_width_px
    view_height_px: int = TexturingConfig.view_height_px
    seed: int | None = None


@dg.asset(
    partitions_def=template_partitions,
    code_version=TEXTURING_CODE_VERSION,
    group_name="garments",
    kinds={"png", "parquet"},
    automation_condition=meshes_automation,
    check_specs=[spec(TEXTURE_SCORES, "texture_candidates", "one judge score in [0, 100] per candidate, a valid "
                      "chosen index")],
)
def texture_candidates(
    context: dg.AssetExecutionContext,
    config: TextureCandidatesConfig,
    store: StoreResource,
    texturing: TexturingProvidersResource,
    settings: SettingsResource,
    garment_meshes: list,
):
    """K described and painted textures per mesh (the providers the project settings choose for the template),
    each rendered on it and scored; all scores recorded."""
    artifact_store = store.store()
    chosen = settings.for_template(context.partition_key)
    providers = texturing.providers(chosen)
    candidates = run_or_setting(config.candidates, chosen.texture_candidates)
    request = TexturingRequest(
        mesh_rows=artifact_store.manifest("meshes").rows(garment_meshes),
        config=TexturingConfig(candidates, config.atlas_px, config.view_width_px, config.view_height_px),
        seed=run_or_setting(config.seed, chosen.seed),
        partition=context.partition_key,
        run_id=context.run.run_id,
    )
    result = make_texture_candidates(artifact_store, request, providers, progress=sys.stderr.isatty())
    if not result.rows:
        raise RuntimeError(f"no mesh could be textured; first failure: {result.failures[0]['error']}")
    scores = [s for r in result.rows for s in r["scores"]]
    metadata = {
        "dagster/row_count": len(result.rows),
        "failed": len(result.failures),
        "providers": dg.MetadataValue.json(providers.names()),
        "mean_score": round(sum(scores) / len(scores), 2),
        "mean_chosen_score": round(sum(r["scores"][r["chosen_index"]] for r in result.rows) / len(result.rows), 2),
        "manifest": dg.MetadataValue.path(f"{artifact_store.root}/manifests/texture_candidates"),
    }
    if result.failures:
        metadata["failures"] = dg.MetadataValue.json([f["error"] for f in result.failures[:10]])
    if result.grid_png is not None:
        metadata |= save_preview(artifact_store, "texture_candidates", context.partition_key, result.grid_png)
    yield versioned_output([r["id"] for r in result.rows], result.digest("candidates"), metadata)
    yield texture_scores_check(result.rows)


@dg.asset(
    partitions_def=template_partitions,
    code_version=TEXTURING_CODE_VERSION,
    group_name="garments",
    kinds={"glb", "parquet"},
    automation_condition=meshes_automation,
)
def garments(context: dg.AssetExecutionContext, store: StoreResource, texture_candidates: list):
    """The chosen texture on each mesh: a GLB with the atlas embedded, the keypoint sidecar and a render."""
    artifact_store = store.store()
    candidate_rows = artifact_store.manifest("texture_candidates").rows(texture_candidates)
    mesh_rows = artifact_store.manifest("meshes").rows([r["mesh_id"] for r in candidate_rows])
    result = make_garments(
        artifact_store, candidate_rows, mesh_rows, context.partition_key, context.run.run_id, sys.stderr.isatty()
    )
    metadata = {
        "dagster/row_count": len(result.rows),
        "manifest": dg.MetadataValue.path(f"{artifact_store.root}/manifests/garments"),
        "first_garment": dg.MetadataValue.path(result.rows[0]["path"]),
    }
    if result.grid_png is not None:
        metadata |= save_preview(artifact_store, "garments", context.partition_key, result.grid_png)
    return versioned_output([r["id"] for r in result.rows], result.digest("garments"), metadata)
