# grasp_server parameters, passed to the container with envFrom. Every key is
# a CLAWPLAN_* variable that `grasp_server --help` lists (the test
# tests/deploy/deploy_manifests_test.py checks this). Never put an empty
# value here: grasp_server rejects empty settings (exit 2).
apiVersion: v1
kind: ConfigMap
metadata:
  name: grasp-planner-config
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/part-of: clawplan
data:
  # Concurrency of ONE replica: its compute threads (every analysis runs on
  # one, idle ones help the running analyses' loops). The server's default
  # already follows the container's CPU limit (cgroup quota; deployment.yaml:
  # 2 CPUs): written out here so that the two are changed together. Workers
  # (analyses at once) default to the compute threads; no queue, so a busy
  # replica refuses at once with RetryInfo and the client retries, with
  # round_robin on another pod (a queue only adds latency under overload:
  # README, Service benchmark). HPA adds replicas; this bounds each.
  CLAWPLAN_COMPUTE_THREADS: "2"
  CLAWPLAN_QUEUE: "0"
  # Compute below the threads that answer gRPC (refusals, health probes).
  CLAWPLAN_COMPUTE_NICE: "10"
  # Points per request (as received and after resampling); raise together
  # with the memory limit (a request is ~24 bytes per point on the wire,
  # several times that during the analysis).
  CLAWPLAN_MAX_POINTS: "2000000"
  CLAWPLAN_LOG_LEVEL: "info"
  # Below terminationGracePeriodSeconds (40) in deployment.yaml.
  CLAWPLAN_SHUTDOWN_GRACE_S: "30"
  CLAWPLAN_STREAM_PENDING: "2"
  # Rebalancing: a connection older than 5 min is asked to reconnect (its
  # calls get 30 s to finish), so clients spread over replicas the HPA adds;
  # claw_adapter resends what a closed stream left unanswered.
  CLAWPLAN_MAX_CONNECTION_AGE_S: "300"
  CLAWPLAN_MAX_CONNECTION_AGE_GRACE_S: "30"
  # Logs as one JSON object a line, for the cluster's log shipper.
  CLAWPLAN_LOG_FORMAT: "json"
  # Prometheus metrics at http://POD_IP:9090/metrics (the Deployment's port
  # "metrics" and its prometheus.io/* annotations say the same port). No
  # token and no TLS on it: reachable in the cluster only, never through an
  # Ingress or a LoadBalancer (README.md, "Metrics"). Remove the key to
  # turn metrics off.
  CLAWPLAN_METRICS_LISTEN: "0.0.0.0:9090"
  # TLS: create the Secret grasp-planner-tls (secret.example.yaml), then
  # uncomment these; the Deployment mounts it at /etc/clawplan/tls. Also
  # switch the probes to the exec form (see deployment.yaml): the kubelet's
  # gRPC probe speaks plaintext only.
  # CLAWPLAN_TLS_CERT: "/etc/clawplan/tls/tls.crt"
  # CLAWPLAN_TLS_KEY: "/etc/clawplan/tls/tls.key"
  # CLAWPLAN_TLS_CLIENT_CA: "/etc/clawplan/tls/ca.crt"   # mutual TLS
