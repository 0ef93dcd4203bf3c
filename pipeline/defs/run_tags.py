"""Run tags and asset jobs per resource class: training on a GPU node, everything else on CPU nodes.

On a cluster (deploy/dagster.yaml, docs/deployment.md) the ``K8sRunLauncher`` starts one Kubernetes Job per run
and merges the run's ``dagster-k8s/config`` tag into that Job's pod (``dagster_k8s.job.get_user_defined_k8s_config``
reads it; its keys are dagster-k8s's ``container_config`` / ``pod_spec_config``, the values Kubernetes' own
container and pod-spec fields). ``foldnet/resource`` (``gpu`` | ``cpu``) is what the ``QueuedRunCoordinator``'s tag
concurrency limits count. Locally both are inert: the default run launcher ignores them.

A run gets these tags only when launched through one of ``JOBS`` (a job's tags become its runs' tags); a plain
"Materialize" of an asset in the UI runs the implicit asset job, without them. Dagster runs one partitions
definition per job, so there is one job per stage and resource class, named ``<assets>_on_<cpu|gpu>``.

Assets are selected by name, so that asset modules (``dagger.py``'s schedule job) can import the tags from here.
"""

import json

import dagster as dg

#: dagster_k8s.job.USER_DEFINED_K8S_CONFIG_KEY (not imported: dagster-k8s is the optional ``cluster`` extra)
K8S_CONFIG_TAG = "dagster-k8s/config"
#: the tag that deploy/dagster.yaml's tag_concurrency_limits count
RESOURCE_TAG = "foldnet/resource"
GPU, CPU = "gpu", "cpu"

# Per-run pod resources: starting points for the paper presets, not measured on a cluster (docs/deployment.md).
# A GPU limit is what makes the scheduler pick a GPU node; the toleration lets the pod onto GPU nodes that are
# tainted nvidia.com/gpu:NoSchedule (the usual taint of managed GPU node pools).
K8S_CONFIG = {
    GPU: {
        "container_config": {
            "resources": {
                "requests": {"cpu": "8", "memory": "32Gi"},
                "limits": {"nvidia.com/gpu": 1, "memory": "64Gi"},
            },
        },
        "pod_spec_config": {
            "tolerations": [{"key": "nvidia.com/gpu", "operator": "Exists", "effect": "NoSchedule"}],
        },
    },
    CPU: {
        "container_config": {
            "resources": {
                "requests": {"cpu": "2", "memory": "4Gi"},
                "limits": {"memory": "8Gi"},
            },
        },
    },
}


def run_tags(resource: str) -> dict[str, str]:
    """The run tags of a resource class (``gpu`` | ``cpu``): the pod's resources and the concurrency tag."""
    if resource not in K8S_CONFIG:
        raise ValueError(f"resource {resource!r}: one of {', '.join(K8S_CONFIG)}")
    return {K8S_CONFIG_TAG: json.dumps(K8S_CONFIG[resource], sort_keys=True), RESOURCE_TAG: resource}


GPU_RUN_TAGS = run_tags(GPU)
CPU_RUN_TAGS = run_tags(CPU)

#: job name -> (the assets it materializes, its resource class). One partitions definition per job: template
#: (garments, policies, keypoints, evaluations), template x mode (demonstrations), template x night (DAgger).
JOB_ASSETS: dict[str, tuple[tuple[str, ...], str]] = {
    "garments_on_cpu": (("garment_meshes", "texture_candidates", "garments"), CPU),
    "demonstrations_on_cpu": (("demonstrations",), CPU),
    "policies_on_gpu": (("policies",), GPU),
    "policy_evaluations_on_cpu": (("policy_evaluations",), CPU),
    "dagger_rounds_on_gpu": (("dagger_rounds",), GPU),
    "dagger_evaluations_on_cpu": (("dagger_evaluations",), CPU),
    "keypoint_images_on_cpu": (("keypoint_images",), CPU),
    "keypoint_models_on_gpu": (("keypoint_models",), GPU),
    "keypoint_evaluations_on_cpu": (("keypoint_evaluations",), CPU),
}

#: the training assets, the ones that want a GPU
GPU_ASSETS = tuple(sorted(a for assets, resource in JOB_ASSETS.values() if resource == GPU for a in assets))

JOBS = [
    dg.define_asset_job(
        name,
        selection=dg.AssetSelection.assets(*assets),
        tags=run_tags(resource),
        description=f"{', '.join(assets)} on a {resource.upper()} node (dagster-k8s run tags; inert locally)",
    )
    for name, (assets, resource) in JOB_ASSETS.items()
]
