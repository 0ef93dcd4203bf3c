# The webserver's and the daemon's workspace on a cluster: FoldNet's code location served over gRPC by its
# user-code deployment (`dagster api grpc -m pipeline.definitions -h 0.0.0.0 -p 3030`, docs/deployment.md),
# reached through a Kubernetes Service named foldnet-user-code. Checked by tests/pipeline/test_deploy_config.py.
load_from:
  - grpc_server:
      host: foldnet-user-code
      port: 3030
      location_name: foldnet
