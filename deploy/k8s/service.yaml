# Headless Service: DNS returns one A record per ready pod, so gRPC clients
# can balance per call themselves:
#   target  dns:///grasp-planner.<namespace>.svc.cluster.local:50051
#   service config {"loadBalancingConfig": [{"round_robin": {}}]}
# (a ClusterIP Service would pin each long-lived HTTP/2 connection, and so
# every call of a client, to one pod). See README.md.
apiVersion: v1
kind: Service
metadata:
  name: grasp-planner
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: server
    app.kubernetes.io/part-of: clawplan
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
