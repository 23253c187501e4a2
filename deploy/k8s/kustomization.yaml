# kubectl apply -k deploy/k8s   (add -n <namespace> or set namespace: below)
# Secrets are not included: create them yourself (secret.example.yaml).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
# namespace: clawplan
resources:
  - configmap.yaml
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
