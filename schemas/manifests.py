"""Arrow schemas of the artifact manifests.

Every manifest row describes one immutable artifact.  The schemas are spelled
out (rather than inferred from data) so that a typo or a type drift in a stage
fails loudly at append time instead of silently producing a second, slightly
different column.  ``SCHEMA_VERSION`` is bumped whenever a field changes in a
way that older readers cannot absorb; adding a nullable column does not need a
bump because readers fill missing nullable columns with nulls.
"""

from __future__ import annotations

import types
from collections.abc import Mapping

import pyarrow as pa

SCHEMA_VERSION: int = 1

#: Key under which the schema version is stored in each schema's metadata.
SCHEMA_VERSION_METADATA_KEY: bytes = b"foldnet.schema_version"

BASE_FIELDS: list[pa.Field] = [
    pa.field("id", pa.string(), nullable=False),
    pa.field("kind", pa.string(), nullable=False),
    pa.field("stage", pa.string(), nullable=False),
    pa.field("partition", pa.string(), nullable=True),
    pa.field("parent_ids", pa.list_(pa.string()), nullable=False),
    pa.field("params_json", pa.string(), nullable=False),
    pa.field("seed", pa.int64(), nullable=True),
    pa.field("code_version", pa.string(), nullable=False),
    pa.field("content_hash", pa.string(), nullable=False),
    pa.field("path", pa.string(), nullable=False),
    pa.field("size_bytes", pa.int64(), nullable=False),
    pa.field("created_at", pa.timestamp("us", tz="UTC"), nullable=False),
    pa.field("run_id", pa.string(), nullable=True),
    pa.field("schema_version", pa.int16(), nullable=False),
]


def _manifest_schema(*extra: pa.Field) -> pa.Schema:
    """Base fields followed by ``extra``, tagged with the schema version."""
    return pa.schema(
        [*BASE_FIELDS, *extra],
        metadata={SCHEMA_VERSION_METADATA_KEY: str(SCHEMA_VERSION).encode()},
    )


TEMPLATES_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("source_file", pa.string()),
)

MESHES_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("n_vertices", pa.int32()),
    pa.field("n_faces", pa.int32()),
    pa.field("n_seam_vertices", pa.int32()),
    pa.field("min_angle_deg", pa.float64()),
    pa.field("edge_length_mean_m", pa.float64()),
    pa.field("edge_length_min_m", pa.float64()),
    pa.field("edge_length_max_m", pa.float64()),
    pa.field("edge_length_std_m", pa.float64()),
    pa.field("max_keypoint_error_m", pa.float64()),
    pa.field("self_intersecting_pairs", pa.int32()),  # open3d's count on the welded mesh; null in older rows
    pa.field("valid", pa.bool_()),
    pa.field("problems", pa.string()),  # empty string when valid
)

TEXTURE_CANDIDATES_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("mesh_id", pa.string()),
    pa.field("n_candidates", pa.int32()),
    pa.field("prompts", pa.list_(pa.string())),  # one per candidate, in candidate order
    pa.field("scores", pa.list_(pa.float64())),  # the judge's 0-100 per candidate: all kept, not only the winner
    pa.field("chosen_index", pa.int32()),
    pa.field("filtered", pa.bool_()),  # False: the judge did not score ("w/o filter"), the pick was random
    pa.field("describers", pa.list_(pa.string())),  # provider actually used per candidate ("fallback:..." marks)
    pa.field("painters", pa.list_(pa.string())),
    pa.field("judge", pa.string()),
)

GARMENTS_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("mesh_id", pa.string()),
    pa.field("candidates_id", pa.string()),
    pa.field("chosen_index", pa.int32()),
    pa.field("chosen_score", pa.float64()),
    pa.field("scores", pa.list_(pa.float64())),
    pa.field("prompt", pa.string()),
    pa.field("description_json", pa.string()),
    pa.field("describer", pa.string()),
    pa.field("painter", pa.string()),
    pa.field("judge", pa.string()),
    pa.field("n_vertices", pa.int32()),
)

DEMONSTRATIONS_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("garment_id", pa.string()),
    pa.field("dataset_root", pa.string()),  # the LeRobot v2.1 dataset holding the episode
    pa.field("episode_index", pa.int64()),
    pa.field("video_path", pa.string()),
    pa.field("mode", pa.string()),  # perfect | noised
    pa.field("strategy", pa.string()),
    pa.field("length", pa.int32()),  # steps, padding included
    pa.field("fold_distance_m", pa.float64()),  # mean vertex distance to mesh_gt after rigid alignment
    pa.field("failures_recovered", pa.int32()),
    pa.field("flipped", pa.bool_()),
    pa.field("ik_unreached_steps", pa.int32()),
)

POLICIES_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("observation", pa.string()),  # keypoints | image
    pa.field("preset", pa.string()),
    pa.field("steps", pa.int64()),
    pa.field("final_loss", pa.float64()),  # mean masked denoising loss of the last 100 steps
    pa.field("episodes", pa.int64()),
    pa.field("frames", pa.int64()),
    pa.field("dataset_roots", pa.list_(pa.string())),
    pa.field("train_seconds", pa.float64()),
)

POLICY_EVALUATIONS_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("policy_id", pa.string()),
    pa.field("rollouts", pa.int64()),
    pa.field("successes", pa.int64()),
    pa.field("success_rate", pa.float64()),
    pa.field("success_low_95", pa.float64()),  # Wilson score interval
    pa.field("success_high_95", pa.float64()),
    pa.field("failed_grasps", pa.int64()),
    pa.field("rollouts_per_hour", pa.float64()),
)

KEYPOINT_IMAGES_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("images", pa.int64()),  # a COCO keypoints dataset folder: annotations.json, images/, masks/
    pa.field("garments", pa.int64()),
    pa.field("judge", pa.string()),  # heuristic: judged textures ("Ours"); none: random candidates ("w/o filter")
    pa.field("visible_fraction", pa.float64()),  # of all keypoint labels
    pa.field("hidden_fraction", pa.float64()),
    pa.field("images_per_second", pa.float64()),
)

KEYPOINT_MODELS_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("preset", pa.string()),
    pa.field("steps", pa.int64()),
    pa.field("first_loss", pa.float64()),  # heatmap BCE, mean of the first 10 steps
    pa.field("final_loss", pa.float64()),  # mean of the last 50 steps
    pa.field("images", pa.int64()),
    pa.field("train_seconds", pa.float64()),
    pa.field("samples_per_second", pa.float64()),
)

KEYPOINT_EVALUATIONS_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("template_name", pa.string()),
    pa.field("category", pa.string()),
    pa.field("detector_id", pa.string()),
    pa.field("dataset_id", pa.string()),
    pa.field("images", pa.int64()),
    pa.field("map_4_8", pa.float64()),  # mean AP over channels and the 4 / 8 px thresholds, visible keypoints
    pa.field("ap_4px", pa.float64()),
    pa.field("ap_8px", pa.float64()),
    pa.field("akd_px", pa.float64()),  # mean distance of detected visible keypoints
    pa.field("miss_rate", pa.float64()),  # visible keypoints without a detection
    pa.field("ms_per_image", pa.float64()),
)

#: Items a stage could not make (e.g. a provider that kept failing). Not artifacts: ``path`` is empty and the
#: failed item's would-be id is ``item_id``, so a re-run retries it.
FAILURES_SCHEMA: pa.Schema = _manifest_schema(
    pa.field("item_id", pa.string()),
    pa.field("provider", pa.string()),
    pa.field("error", pa.string()),
)

#: Registered manifests by name; adding a manifest is one line here.
MANIFEST_SCHEMAS: Mapping[str, pa.Schema] = types.MappingProxyType(
    {
        "templates": TEMPLATES_SCHEMA,
        "meshes": MESHES_SCHEMA,
        "texture_candidates": TEXTURE_CANDIDATES_SCHEMA,
        "garments": GARMENTS_SCHEMA,
        "demonstrations": DEMONSTRATIONS_SCHEMA,
        "failures": FAILURES_SCHEMA,
        "policies": POLICIES_SCHEMA,
        "policy_evaluations": POLICY_EVALUATIONS_SCHEMA,
        "keypoint_images": KEYPOINT_IMAGES_SCHEMA,
        "keypoint_models": KEYPOINT_MODELS_SCHEMA,
        "keypoint_evaluations": KEYPOINT_EVALUATIONS_SCHEMA,
    }
)
