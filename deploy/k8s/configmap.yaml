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
  # Concurrency of ONE replica: analyses that run at once and requests that
  # may wait. Keep workers x threads-per-request close to the container's
  # CPU (deployment.yaml: 2 CPUs); the server's own default is the node's
  # cores, which ignores the CPU limit. HPA adds replicas; this bounds each.
  CLAWPLAN_WORKERS: "2"
  CLAWPLAN_QUEUE: "4"
  CLAWPLAN_THREADS_PER_REQUEST: "1"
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
