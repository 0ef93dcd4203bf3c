"""Texturing assets: K candidate textures per mesh, scored by the judge, and the textured garments."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import json
import sys

import dagster as dg

from stages.texturing.combine import Providers, TexturingConfig
from stages.texturing.generate import TEXTURING_CODE_VERSION, TexturingRequest, make_garments, make_texture_candidates
from stages.texturing.providers import make_describer, make_judge, make_painter

from .garments import meshes_automation
from .outputs import save_preview, versioned_output
from .partitions import template_partitions
from .resources import StoreResource


class TexturingProvidersResource(dg.ConfigurableResource):
    """Which describer, painter and judge run, with their options as JSON (endpoints, checkpoint paths...).

    Keys never go here: networked providers name the environment variable that holds theirs.
    """

    describer: str = "grammar"  # grammar | openai
    describer_options_json: str = "{}"
    painter: str = "procedural"  # procedural | diffusers | openai
    painter_options_json: str = "{}"
    judge: str = "heuristic"  # heuristic | openai | none (the "w/o filter" ablation)
    judge_options_json: str = "{}"
    offline_fallbacks: bool = False  # a failing provider hands over to the offline one instead of failing the mesh

    def providers(self) -> Providers:
        def options(field: str) -> dict:
            try:
                return json.loads(getattr(self, field))
            except json.JSONDecodeError as error:
                raise ValueError(f"texturing resource, {field}: not JSON ({error})") from None

        made = (
            make_describer(self.describer, **options("describer_options_json")),
            make_painter(self.painter, **options("painter_options_json")),
            make_judge(self.judge, **options("judge_options_json")),
        )
        return Providers.with_offline_fallbacks(*made) if self.offline_fallbacks else Providers(*made)


class TextureCandidatesConfig(dg.Config):
    candidates: int = TexturingConfig.candidates  # K textures per mesh
    atlas_px: int = TexturingConfig.atlas_px
    view_width_px: int = TexturingConfig.view_width_px
    view_height_px: int = TexturingConfig.view_height_px
    seed: int = 0


def _mesh_rows(store, mesh_ids: list) -> list:
    rows = {r["id"]: r for r in store.manifest("meshes").read().to_pylist()}
    missing = [m for m in mesh_ids if m not in rows]
    if missing:
        raise KeyError(f"meshes manifest lacks {len(missing)} upstream mesh id(s), e.g. {missing[0]}")
    return [rows[m] for m in mesh_ids]


@dg.asset(
    partitions_def=template_partitions,
    code_version=TEXTURING_CODE_VERSION,
    group_name="garments",
    kinds={"png", "parquet"},
    automation_condition=meshes_automation,
)
def texture_candidates(
    context: dg.AssetExecutionContext,
    config: TextureCandidatesConfig,
    store: StoreResource,
    texturing: TexturingProvidersResource,
    garment_meshes: list,
):
    """K described and painted textures per mesh, each rendered on it and scored; all scores recorded."""
    artifact_store = store.store()
    providers = texturing.providers()
    request = TexturingRequest(
        mesh_rows=_mesh_rows(artifact_store, garment_meshes),
        config=TexturingConfig(config.candidates, config.atlas_px, config.view_width_px, config.view_height_px),
        seed=config.seed,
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
    return versioned_output([r["id"] for r in result.rows], result.digest("candidates"), metadata)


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
    by_id = {r["id"]: r for r in artifact_store.manifest("texture_candidates").read().to_pylist()}
    candidate_rows = [by_id[c] for c in texture_candidates]
    mesh_rows = _mesh_rows(artifact_store, [r["mesh_id"] for r in candidate_rows])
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

