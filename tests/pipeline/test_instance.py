import os

import dagster as dg

from pipeline.instance import DAGSTER_HOME_ENV, dagster_home_for, prepare_dagster_home


def test_project_instance_is_local_persistent_and_sized_for_two_cores(tmp_path, monkeypatch):
    monkeypatch.delenv(DAGSTER_HOME_ENV, raising=False)
    home = prepare_dagster_home(str(tmp_path / "data"))
    assert home == tmp_path / "data" / "dagster" and home.is_absolute()
    assert os.environ[DAGSTER_HOME_ENV] == str(home)
    instance = dg.DagsterInstance.from_config(str(home))
    # what the run queue daemon reads
    assert instance.get_concurrency_config().run_queue_config.max_concurrent_runs == 2
    assert "sqlite" in type(instance.run_storage).__name__.lower()
    # a user's edit of dagster.yaml survives
    (home / "dagster.yaml").write_text("telemetry:\n  enabled: false\n")
    prepare_dagster_home(str(tmp_path / "data"))
    assert (home / "dagster.yaml").read_text() == "telemetry:\n  enabled: false\n"


def test_remote_data_root_keeps_the_instance_local(monkeypatch):
    monkeypatch.delenv(DAGSTER_HOME_ENV, raising=False)
    assert "://" not in str(dagster_home_for("s3://bucket/foldnet"))


def test_the_executor_resource_is_the_stages_executor_chosen_by_setting(monkeypatch):
    import pytest

    from pipeline.defs.resources import ExecutorResource, default_resources
    from stages.executor import Executor

    assert ExecutorResource().executor() == Executor()
    assert ExecutorResource(kind="ray", ray_address="auto").executor() == Executor("ray", "auto")
    with pytest.raises(ValueError, match="executor 'spark'"):
        ExecutorResource(kind="spark").executor()
    monkeypatch.setenv("FOLDNET_EXECUTOR", "ray")
    monkeypatch.setenv("FOLDNET_RAY_ADDRESS", "head:6379")
    assert default_resources("/tmp/x")["executor"].executor() == Executor("ray", "head:6379")
