# Keeps at least one grasp_server serving through node drains and upgrades.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: grasp-planner
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: server
    app.kubernetes.io/part-of: clawplan
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: grasp-planner
      app.kubernetes.io/component: server
