# EXAMPLE for clusters that run the Prometheus Operator (it defines the
# ServiceMonitor kind; `kubectl apply` fails with "no matches for kind
# ServiceMonitor" elsewhere, which is why kustomization.yaml does not
# include this file). Apply it next to the kustomization:
#   kubectl apply -n <namespace> -f deploy/k8s/servicemonitor.example.yaml
# Without the operator, the pod annotations in deployment.yaml
# (prometheus.io/scrape, /port, /path) serve the same purpose.
#
# A headless Service of the metrics port alone (the gRPC Service,
# service.yaml, keeps one port for clients), and the ServiceMonitor that
# scrapes every pod behind it. Your Prometheus resource must select this
# ServiceMonitor: set the label its serviceMonitorSelector asks for (often
# release: <helm release name>) in metadata.labels below.
apiVersion: v1
kind: Service
metadata:
  name: grasp-planner-metrics
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: metrics
    app.kubernetes.io/part-of: clawplan
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: server
  ports:
    - name: metrics
      port: 9090
      targetPort: metrics
      protocol: TCP
---
apiVersion: monitoring.coreos.com/v1
kind: ServiceMonitor
metadata:
  name: grasp-planner
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/part-of: clawplan
spec:
  selector:
    matchLabels:
      app.kubernetes.io/name: grasp-planner
      app.kubernetes.io/component: metrics
  endpoints:
    - port: metrics
      path: /metrics
      interval: 15s
      scrapeTimeout: 5s
