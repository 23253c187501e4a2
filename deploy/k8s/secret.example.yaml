# EXAMPLE ONLY - PLACEHOLDER VALUES. Do not apply as is and do not commit
# real values: create the Secrets from your own material instead, e.g.
#   kubectl create secret generic grasp-planner-auth --from-file=token=./token.txt
#   kubectl create secret tls grasp-planner-tls --cert=server.crt --key=server.key
#     (for mutual TLS add ca.crt: kubectl create secret generic grasp-planner-tls \
#        --type=kubernetes.io/tls --from-file=tls.crt=server.crt \
#        --from-file=tls.key=server.key --from-file=ca.crt=clients-ca.crt)
# Both Secrets are optional for the Deployment: without grasp-planner-auth
# the server runs without authentication; grasp-planner-tls is only read
# once the CLAWPLAN_TLS_* keys are enabled in configmap.yaml.
# kustomization.yaml deliberately does not include this file.
apiVersion: v1
kind: Secret
metadata:
  name: grasp-planner-auth
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/part-of: clawplan
  annotations:
    clawplan.example/placeholder: "true - replace before use"
type: Opaque
stringData:
  # Bearer token every GraspPlanner call must carry
  # (grasp_client --token-file F / metadata 'authorization: Bearer TOKEN').
  token: "REPLACE-ME-with-a-long-random-token"
---
apiVersion: v1
kind: Secret
metadata:
  name: grasp-planner-tls
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/part-of: clawplan
  annotations:
    clawplan.example/placeholder: "true - replace before use"
type: kubernetes.io/tls
stringData:
  tls.crt: |
    -----BEGIN CERTIFICATE-----
    REPLACE-ME: server certificate chain (PEM)
    -----END CERTIFICATE-----
  tls.key: |
    -----BEGIN PRIVATE KEY-----
    REPLACE-ME: server private key (PEM)
    -----END PRIVATE KEY-----
  ca.crt: |
    -----BEGIN CERTIFICATE-----
    REPLACE-ME: CA client certificates must chain to (mutual TLS only)
    -----END CERTIFICATE-----
