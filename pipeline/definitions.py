"""The Dagster code location of FoldNet (``dagster dev -m pipeline.definitions``)."""

from __future__ import annotations

import dagster as dg

from .defs.automation import automation_sensor, template_file_sensor
from .defs.dagger import dagger_evaluations, dagger_rounds, nightly_dagger_round
from .defs.demonstrations import demonstrations
from .defs.garments import garment_meshes, garment_templates
from .defs.keypoints import keypoint_evaluations, keypoint_images, keypoint_models
from .defs.learning import policies, policy_evaluations
from .defs.resources import default_resources
from .defs.run_tags import JOBS
from .defs.texturing import garments, texture_candidates


def build_definitions(data_root: str | None = None, templates_dir: str | None = None) -> dg.Definitions:
    """All definitions; resources from flags or the environment (see ``default_resources``)."""
    return dg.Definitions(
        assets=[garment_templates, garment_meshes, texture_candidates, garments, demonstrations, policies,
                policy_evaluations, dagger_rounds, dagger_evaluations, keypoint_images, keypoint_models,
                keypoint_evaluations],
        sensors=[template_file_sensor, automation_sensor],
        schedules=[nightly_dagger_round],
        jobs=JOBS,  # one per stage and resource class, with the run tags that pick a cluster node
        resources=default_resources(data_root, templates_dir),
        # One asset partition per run: in-process execution avoids a subprocess per step (seconds on 2 cores).
        executor=dg.in_process_executor,
    )


@dg.definitions
def defs() -> dg.Definitions:
    return build_definitions()
