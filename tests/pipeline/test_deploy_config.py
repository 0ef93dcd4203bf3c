"""deploy/dagster.yaml and deploy/workspace.yaml against Dagster's own config schemas, the GPU/CPU run tags against
dagster-k8s's reading of them, and the per-resource jobs against the asset graph. No Postgres or Kubernetes needed:
configs are validated (and the launcher built) but nothing connects."""

import json
import shutil
from pathlib import Path

import dagster as dg
import pytest
import yaml
from dagster._config import process_config, resolve_to_config_type
from dagster._core.errors import DagsterInvalidConfigError
from dagster._core.instance.ref import InstanceRef
from dagster._core.storage.dagster_run import DagsterRun
from dagster._core.workspace.config_schema import process_workspace_config
from dagster._serdes.config_class import ConfigurableClassData, class_from_code_pointer
from dagster_k8s.job import (  # the [test] extra installs dagster-k8s and dagster-postgres
    USER_DEFINED_K8S_CONFIG_KEY,
    construct_dagster_k8s_job,
    get_user_defined_k8s_config,
)

from pipeline.defs.run_tags import (
    CPU_RUN_TAGS,
    GPU_ASSETS,
    GPU_RUN_TAGS,
    JOB_ASSETS,
    JOBS,
    K8S_CONFIG_TAG,
    RESOURCE_TAG,
    run_tags,
)
from stages.garments import DEFAULT_TEMPLATES_DIR

DEPLOY = Path(__file__).resolve().parents[2] / "deploy"
PG_ENV = {"DAGSTER_PG_HOST": "pg", "DAGSTER_PG_USERNAME": "foldnet", "DAGSTER_PG_PASSWORD": "secret",
          "DAGSTER_PG_DB": "dagster"}  # fmt: skip
# What the instance ref carries, each a ConfigurableClassData, and the class each must name.
SECTIONS = {
    "storage_data": "dagster_postgres.DagsterPostgresStorage",
    "run_storage_data": "dagster_postgres.PostgresRunStorage",
    "event_storage_data": "dagster_postgres.PostgresEventLogStorage",
    "schedule_storage_data": "dagster_postgres.PostgresScheduleStorage",
    "run_coordinator_data": "dagster._core.run_coordinator.QueuedRunCoordinator",
    "run_launcher_data": "dagster_k8s.K8sRunLauncher",
}


@pytest.fixture
def pg_env(monkeypatch):
    for key, value in PG_ENV.items():
        monkeypatch.setenv(key, value)


def _instance_dir(tmp_path: Path, edit=None) -> Path:
    """A DAGSTER_HOME-like folder with deploy/dagster.yaml, or an edited copy of it."""
    folder = tmp_path / "home"
    folder.mkdir()
    if edit is None:
        shutil.copy(DEPLOY / "dagster.yaml", folder / "dagster.yaml")
    else:
        config = yaml.safe_load((DEPLOY / "dagster.yaml").read_text())
        edit(config)
        (folder / "dagster.yaml").write_text(yaml.safe_dump(config))
    return folder


def _validate(folder: Path) -> InstanceRef:
    """Dagster's loading path short of connecting: the instance schema (InstanceRef.from_dir), then each class's
    own config_type() with env: entries resolved (what ConfigurableClassData.rehydrate does before instantiating)."""
    ref = InstanceRef.from_dir(str(folder))
    for section in SECTIONS:
        data = getattr(ref, section)
        klass = class_from_code_pointer(data.module_name, data.class_name)
        result = process_config(resolve_to_config_type(klass.config_type()), data.config_dict)
        if not result.success:
            raise DagsterInvalidConfigError(f"{section}: {data.class_name}", result.errors, data.config_dict)
    return ref


def _launcher(ref: InstanceRef, tmp_path: Path):
    """The K8sRunLauncher built from the file, as the daemon builds it, but with a dummy kubeconfig instead of the
    in-cluster one (the client is configured, never called)."""
    kubeconfig = tmp_path / "kubeconfig"
    kubeconfig.write_text(yaml.safe_dump({
        "apiVersion": "v1", "kind": "Config", "current-context": "test",
        "clusters": [{"name": "test", "cluster": {"server": "https://127.0.0.1:1"}}],
        "users": [{"name": "test", "user": {"token": "unused"}}],
        "contexts": [{"name": "test", "context": {"cluster": "test", "user": "test"}}],
    }))  # fmt: skip
    data = ref.run_launcher_data
    config = dict(data.config_dict, load_incluster_config=False, kubeconfig_file=str(kubeconfig))
    return ConfigurableClassData(data.module_name, data.class_name, yaml.safe_dump(config)).rehydrate()


def _run_pod(launcher, tags: dict):
    """The pod spec of the Kubernetes Job the launcher would create for a run with these tags (the steps of
    K8sRunLauncher._launch_k8s_job_with_args, without the API call)."""
    run = DagsterRun(job_name="test_job", run_id="0123abcd", tags=tags)
    context = launcher.get_container_context_for_run(run)
    job = construct_dagster_k8s_job(
        context.get_k8s_job_config(job_image="foldnet:test", run_launcher=launcher), ["dagster", "api"],
        "dagster-run-0123abcd", user_defined_k8s_config=context.run_k8s_config, component="run_worker",
    )  # fmt: skip
    return job.spec.template.spec


# -- deploy/dagster.yaml ------------------------------------------------------------------------------------------


def test_instance_config_validates_with_postgres_k8s_and_a_queue(tmp_path, pg_env):
    ref = _validate(_instance_dir(tmp_path))
    for section, path in SECTIONS.items():
        data = getattr(ref, section)
        assert f"{data.module_name}.{data.class_name}" == path, section
    assert ref.storage_data.config_dict["postgres_db"]["hostname"] == {"env": "DAGSTER_PG_HOST"}
    queue = ref.run_coordinator_data.rehydrate().get_run_queue_config()
    limits = {(limit["key"], limit["value"]): limit["limit"] for limit in queue.tag_concurrency_limits}
    assert limits[(RESOURCE_TAG, "gpu")] >= 1 and limits[(RESOURCE_TAG, "cpu")] >= 1
    assert ref.settings["telemetry"] == {"enabled": False}


def test_no_credential_is_literal():
    """Every Postgres credential is an env: entry, never a value in the file."""
    db = yaml.safe_load((DEPLOY / "dagster.yaml").read_text())["storage"]["postgres"]["postgres_db"]
    for key in ("hostname", "username", "password", "db_name"):
        assert set(db[key]) == {"env"}, key
    assert {db[k]["env"] for k in ("hostname", "username", "password", "db_name")} == set(PG_ENV)


def test_an_unset_credential_variable_is_an_error(tmp_path, pg_env, monkeypatch):
    monkeypatch.delenv("DAGSTER_PG_PASSWORD")
    with pytest.raises(DagsterInvalidConfigError, match="DAGSTER_PG_PASSWORD"):
        _validate(_instance_dir(tmp_path))


def _set(path: str, value):
    def edit(config):
        *parents, last = path.split(".")
        for part in parents:
            config = config[part]
        config[last] = value

    return edit


def _rename(path: str, new: str):
    def edit(config):
        *parents, last = path.split(".")
        for part in parents:
            config = config[part]
        config[new] = config.pop(last)

    return edit


@pytest.mark.parametrize("edit", [
    _rename("run_launcher", "run_launchr"),  # a misspelled top-level key (the instance schema)
    _rename("storage.postgres.postgres_db.db_name", "dbname"),  # a misspelled storage key (pg_config)
    _rename("run_launcher.config.job_namespace", "job_namespce"),  # a misspelled launcher key (dagster-k8s)
    _set("run_launcher.config.load_incluster_config", "yes"),  # a wrong type (bool)
    _set("run_coordinator.config.max_concurrent_runs", "twenty"),  # a wrong type (int)
    _set("run_coordinator.config.tag_concurrency_limits", [{"key": RESOURCE_TAG, "value": "gpu"}]),  # no limit
    _set("run_launcher.config.env_secrets", "foldnet-store-credentials"),  # a string for a list
], ids=["top-level-key", "storage-key", "launcher-key", "launcher-bool", "queue-int", "queue-limit",
        "launcher-list"])  # fmt: skip
def test_a_broken_copy_is_rejected(tmp_path, pg_env, edit):
    with pytest.raises(DagsterInvalidConfigError):  # the file as committed passes (the first test)
        _validate(_instance_dir(tmp_path, edit))


def test_workspace_validates_and_a_broken_one_does_not():
    workspace = yaml.safe_load((DEPLOY / "workspace.yaml").read_text())
    assert process_workspace_config(workspace).success
    server = workspace["load_from"][0]["grpc_server"]
    assert server["port"] == 3030
    broken = {"load_from": [{"grpc_server": {**server, "port": "three thousand"}}]}
    assert not process_workspace_config(broken).success
    assert not process_workspace_config({"load_from": [{"grpc_servr": server}]}).success


# -- run tags, as dagster-k8s reads them ---------------------------------------------------------------------------


def test_tag_key_is_dagster_k8s_own():
    assert K8S_CONFIG_TAG == USER_DEFINED_K8S_CONFIG_KEY


def test_gpu_tags_parse_as_user_defined_k8s_config():
    config = get_user_defined_k8s_config(GPU_RUN_TAGS)
    assert config.container_config["resources"]["limits"]["nvidia.com/gpu"] == 1
    assert set(config.container_config["resources"]["requests"]) == {"cpu", "memory"}
    assert config.pod_spec_config["tolerations"][0]["key"] == "nvidia.com/gpu"
    cpu = get_user_defined_k8s_config(CPU_RUN_TAGS)
    assert "nvidia.com/gpu" not in json.dumps(cpu.to_dict())
    assert set(cpu.container_config["resources"]["requests"]) == {"cpu", "memory"}
    with pytest.raises(ValueError, match="one of"):
        run_tags("tpu")


@pytest.mark.parametrize("k8s_config", [
    {"contaner_config": {"resources": {}}},  # not a dagster-k8s key (its tag schema)
    {"container_config": {"resourcs": {"limits": {"nvidia.com/gpu": 1}}}},  # not a V1Container field
    {"pod_spec_config": {"toleration": []}},  # not a V1PodSpec field
])  # fmt: skip
def test_a_misspelled_tag_is_rejected(k8s_config):
    with pytest.raises(Exception, match="resourcs|toleration|contaner_config|Error in tags"):
        get_user_defined_k8s_config({USER_DEFINED_K8S_CONFIG_KEY: json.dumps(k8s_config)})


def test_the_launcher_puts_a_gpu_run_on_a_gpu_and_a_cpu_run_not(tmp_path, pg_env):
    launcher = _launcher(_validate(_instance_dir(tmp_path)), tmp_path)
    assert launcher.job_namespace == "foldnet"
    gpu = _run_pod(launcher, GPU_RUN_TAGS)
    container = gpu.containers[0]
    assert container.resources.limits["nvidia.com/gpu"] in (1, "1")
    assert {t.key for t in gpu.tolerations} == {"nvidia.com/gpu"}
    # the launcher's settings reach the pod too: store credentials, the Postgres password, the shared data root
    assert {s.config_map_ref.name for s in container.env_from if s.config_map_ref} == {"foldnet-env"}
    assert {s.secret_ref.name for s in container.env_from if s.secret_ref} == {"foldnet-store-credentials"}
    assert "DAGSTER_PG_PASSWORD" in {e.name for e in container.env}
    assert [(m.name, m.mount_path) for m in container.volume_mounts] == [("foldnet-data", "/data")]
    assert container.image == "foldnet:test" and container.image_pull_policy == "IfNotPresent"
    cpu = _run_pod(launcher, CPU_RUN_TAGS).containers[0]
    assert "nvidia.com/gpu" not in (cpu.resources.limits or {}) and cpu.resources.requests["cpu"] == "2"


def test_the_launcher_refuses_pod_fields_outside_its_allowlist(tmp_path, pg_env):
    launcher = _launcher(_validate(_instance_dir(tmp_path)), tmp_path)
    privileged = {USER_DEFINED_K8S_CONFIG_KEY: json.dumps({"pod_spec_config": {"host_network": True}})}
    with pytest.raises(Exception, match="host_network"):
        _run_pod(launcher, privileged)


# -- jobs per resource class ---------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def defs(tmp_path_factory):
    """The project's definitions with JOBS (added here until build_definitions carries them)."""
    from pipeline.definitions import build_definitions

    root = tmp_path_factory.mktemp("data")
    base = build_definitions(str(root), str(DEFAULT_TEMPLATES_DIR))
    if {job.name for job in JOBS} <= {getattr(job, "name", None) for job in base.jobs or []}:
        return base
    return dg.Definitions.merge(base, dg.Definitions(jobs=JOBS))


def test_jobs_select_their_assets_and_carry_their_tags(defs):
    for name, (assets, resource) in JOB_ASSETS.items():
        job = defs.resolve_job_def(name)
        assert {key.to_user_string() for key in job.asset_layer.selected_asset_keys} == set(assets), name
        assert job.partitions_def is not None, name  # one partitions definition per job: backfills work
        assert job.run_tags[RESOURCE_TAG] == resource
        assert get_user_defined_k8s_config(job.run_tags).to_dict() == get_user_defined_k8s_config(
            run_tags(resource)).to_dict()  # fmt: skip


def test_training_is_on_gpu_and_every_asset_is_in_one_job(defs):
    assert set(GPU_ASSETS) == {"policies", "dagger_rounds", "keypoint_models"}
    materializable = {key.to_user_string() for key in defs.resolve_asset_graph().materializable_asset_keys}
    in_jobs = [asset for assets, _ in JOB_ASSETS.values() for asset in assets]
    assert sorted(in_jobs) == sorted(set(in_jobs)), "an asset in two jobs"
    assert set(in_jobs) == materializable, "an asset without a resource class (add it to JOB_ASSETS)"


def test_a_misspelled_asset_name_fails_to_resolve(defs):
    broken = dg.define_asset_job("broken_on_gpu", selection=dg.AssetSelection.assets("polices"), tags=GPU_RUN_TAGS)
    assets = [a for a in defs.assets or [] if isinstance(a, dg.AssetsDefinition)]
    with pytest.raises(dg.DagsterInvalidDefinitionError, match="broken_on_gpu") as failure:
        dg.Definitions(assets=assets, jobs=[broken], resources=defs.resources).resolve_job_def("broken_on_gpu")
    assert "polices" in str(failure.value.__cause__)
