# Scales the brain on CPU. Scale-down is slow and gentle: a removed pod's
# players reconnect elsewhere and start fresh sessions.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: ss2d-brain
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: ss2d-brain
  minReplicas: 1
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 60
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 900
      policies:
        - type: Pods
          value: 1
          periodSeconds: 300
