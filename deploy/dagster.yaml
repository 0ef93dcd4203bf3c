# The Dagster instance of a FoldNet cluster (docs/deployment.md): Postgres storage, one Kubernetes Job per run,
# a queue with at most 2 GPU runs at once. Mount it as $DAGSTER_HOME/dagster.yaml of the webserver and the
# daemon, e.g. from the `dagster-instance` ConfigMap that instance_config_map below names:
#   kubectl -n foldnet create configmap dagster-instance --from-file=dagster.yaml=deploy/dagster.yaml
# Run pods get the instance from the launcher with each run; no credential is written here: each `env:` entry
# is read from that environment variable where the instance is loaded (webserver, daemon, run pod).
# Checked by tests/pipeline/test_deploy_config.py against Dagster's and dagster-k8s's own config schemas.

# Run, event-log and schedule storage, all three in one Postgres database (dagster-postgres).
storage:
  postgres:
    postgres_db:
      hostname: {env: DAGSTER_PG_HOST}
      username: {env: DAGSTER_PG_USERNAME}
      password: {env: DAGSTER_PG_PASSWORD}
      db_name: {env: DAGSTER_PG_DB}
      port: 5432

# Runs wait in a queue (the daemon dequeues them): at most 20 at once, of which at most 2 on a GPU and 16 on
# CPU nodes, counted by the foldnet/resource tag the jobs in pipeline/defs/run_tags.py set.
run_coordinator:
  module: dagster.core.run_coordinator
  class: QueuedRunCoordinator
  config:
    max_concurrent_runs: 20
    tag_concurrency_limits:
      - key: foldnet/resource
        value: gpu
        limit: 2
      - key: foldnet/resource
        value: cpu
        limit: 16

# One Kubernetes Job per run, in the image the code location reports (its DAGSTER_CURRENT_IMAGE), else job_image.
run_launcher:
  module: dagster_k8s
  class: K8sRunLauncher
  config:
    job_namespace: foldnet
    # job_image: registry.example.com/foldnet:<tag>   # only without a user-code deployment that reports its image
    image_pull_policy: IfNotPresent
    service_account_name: dagster
    instance_config_map: dagster-instance
    # Secret with key postgresql-password, exported to run pods as DAGSTER_PG_PASSWORD
    postgres_password_secret: dagster-postgresql-secret
    # DAGSTER_PG_HOST, DAGSTER_PG_USERNAME, DAGSTER_PG_DB, FOLDNET_DATA (the data root), FOLDNET_TEMPLATES
    env_config_maps:
      - foldnet-env
    # the store's credentials (AWS_ACCESS_KEY_ID, AWS_SECRET_ACCESS_KEY, ...) and any texturing API key
    env_secrets:
      - foldnet-store-credentials
    # A shared ReadWriteMany volume at the data root: demonstrations, training and keypoints need a local or
    # mounted root (docs/deployment.md); set FOLDNET_DATA=/data in foldnet-env.
    volumes:
      - name: foldnet-data
        persistentVolumeClaim:
          claimName: foldnet-data
    volume_mounts:
      - name: foldnet-data
        mount_path: /data
    fail_pod_on_run_failure: true
    # Runs may set only these pod fields by their dagster-k8s/config tag (the GPU/CPU tags of run_tags.py).
    only_allow_user_defined_k8s_config_fields:
      container_config:
        resources: true
      pod_spec_config:
        tolerations: true
        node_selector: true

# A run pod waiting for a GPU node to scale up is not a failed start for 20 minutes.
run_monitoring:
  enabled: true
  start_timeout_seconds: 1200

telemetry:
  enabled: false
