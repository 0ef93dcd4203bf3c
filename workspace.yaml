# For `dagster-webserver -w workspace.yaml` / `dagster-daemon run -w workspace.yaml`; `foldnet ui` needs no file.
load_from:
  - python_module: pipeline.definitions
