# Scales the number of grasp_server replicas on CPU. Each replica's own
# concurrency stays bounded by its compute threads and workers
# (configmap.yaml); a busy replica answers RESOURCE_EXHAUSTED with RetryInfo,
# which grasp_client retries (--attempts) on another backend.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: grasp-planner
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: server
    app.kubernetes.io/part-of: clawplan
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: grasp-planner
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70     # of the 2-CPU request
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
