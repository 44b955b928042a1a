# One hmdposer node per pod. Sessions are stateful (each holds its LSTM state), so a client
# stays on the pod that accepted it: route gRPC streams / WebSockets with session affinity or
# let the client reconnect elsewhere and start over. Scale on hmdposer_sessions_live and
# hmdposer_queued_ticks (docs/api.md#metrics), not on CPU alone.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: hmdposer
  labels: {app: hmdposer}
spec:
  replicas: 2
  selector:
    matchLabels: {app: hmdposer}
  template:
    metadata:
      labels: {app: hmdposer}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: /metrics
    spec:
      # Above preStop + --drain-timeout-s: SIGTERM sends every session a draining notice,
      # flushes complete ticks and closes the streams, all within the drain time-out.
      terminationGracePeriodSeconds: 15
      containers:
        - name: hmdposer
          image: hmdposer:latest
          args: ["--drain-timeout-s", "5"]
          lifecycle:
            # Time for the endpoints to drop this pod before SIGTERM, so that no new session
            # lands on a replica that is about to drain (the kubelet's own sleep, Kubernetes 1.30+).
            preStop:
              sleep: {seconds: 3}
          env:
            # Tenants and their quotas (docs/api.md); without them the server binds loopback only.
            # The Secret's file is reread when the kubelet updates it.
            - {name: HMDPOSER_API_KEYS, value: /etc/hmdposer/keys.json}
            # Metrics and probes on a port the Service does not expose.
            - {name: HMDPOSER_ADMIN_ADDR, value: "0.0.0.0:9090"}
            # Below the default model's lowest measured knee on 2 cores (docs/performance.md).
            - {name: HMDPOSER_MAX_SESSIONS, value: "192"}
            # One model worker per core the pod may use.
            - {name: HMDPOSER_WORKERS, value: "2"}
          volumeMounts:
            - {name: api-keys, mountPath: /etc/hmdposer, readOnly: true}
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: http, containerPort: 8080}
            - {name: admin, containerPort: 9090}
          resources:
            requests: {cpu: "2", memory: 512Mi}
            limits: {cpu: "2", memory: 1Gi}
          # Ready only after every model worker optimised its plans and stepped the model.
          readinessProbe:
            httpGet: {path: /readyz, port: admin}
            periodSeconds: 2
          livenessProbe:
            httpGet: {path: /healthz, port: admin}
            periodSeconds: 10
          startupProbe:
            httpGet: {path: /healthz, port: admin}
            failureThreshold: 30
            periodSeconds: 2
      volumes:
        # kubectl create secret generic hmdposer-api-keys --from-file=keys.json
        - name: api-keys
          secret: {secretName: hmdposer-api-keys}
---
apiVersion: v1
kind: Service
metadata:
  name: hmdposer
spec:
  selector: {app: hmdposer}
  sessionAffinity: ClientIP
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
    - {name: http, port: 8080, targetPort: http}
