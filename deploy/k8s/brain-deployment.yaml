# ss2d-brain pods. Each serves gRPC on 50051 (PlayerSession, BrainAdmin,
# grpc.health.v1, reflection) and Prometheus on 9464.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ss2d-brain
  labels:
    app.kubernetes.io/name: ss2d-brain
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: ss2d-brain
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ss2d-brain
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      # Longer than --shutdown_grace: streams drain, then the pod exits.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: brain
          image: ss2d-brain
          imagePullPolicy: IfNotPresent
          args:
            - --workers=0
            - --max_sessions=1024
            - --shutdown_grace=20s
            - --strategy_dir=/etc/ss2d/strategies
          env:
            - name: SS2D_ADMIN_TOKEN
              valueFrom:
                secretKeyRef:
                  name: ss2d-admin
                  key: token
                  optional: true
          ports:
            - name: grpc
              containerPort: 50051
            - name: metrics
              containerPort: 9464
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50051
            initialDelaySeconds: 5
            periodSeconds: 10
          resources:
            # A decision is CPU-bound; the HPA scales on CPU.
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              memory: 2Gi
          volumeMounts:
            - name: strategies
              mountPath: /etc/ss2d/strategies
              readOnly: true
      volumes:
        - name: strategies
          configMap:
            name: ss2d-strategies
