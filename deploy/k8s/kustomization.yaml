# The brain on Kubernetes:  kubectl apply -k deploy/k8s
# (or kubectl kustomize deploy/k8s to see the manifests). See
# docs/OPERATIONS.md. The admin token comes from an optional Secret:
#   kubectl create secret generic ss2d-admin --from-literal=token=...
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
labels:
  - pairs:
      app.kubernetes.io/part-of: ss2d
    includeSelectors: false
resources:
  - brain-deployment.yaml
  - brain-service.yaml
  - brain-hpa.yaml
configMapGenerator:
  # Strategy files, mounted at /etc/ss2d/strategies. A placeholder until
  # strategies are loaded from files (admin ReloadStrategies).
  - name: ss2d-strategies
    files:
      - strategies/README.txt
images:
  - name: ss2d-brain
    newName: ss2d-brain
    newTag: latest
