# The brain's address for proxies: ss2d-brain:50051. ClientIP affinity keeps
# a proxy (and so its session) on one pod across reconnects. Prometheus
# scrapes the pods (annotations in brain-deployment.yaml), not this Service.
apiVersion: v1
kind: Service
metadata:
  name: ss2d-brain
  labels:
    app.kubernetes.io/name: ss2d-brain
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: ss2d-brain
  sessionAffinity: ClientIP
  sessionAffinityConfig:
    clientIP:
      # Longer than a match with its breaks.
      timeoutSeconds: 10800
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
    - name: metrics
      port: 9464
      targetPort: metrics
