# One hmdposer node per pod. Sessions are stateful (each holds its LSTM state) and long-lived,
# so place each session, not each TCP connection: kube-proxy balances connections, which puts
# every user of one backend's HTTP/2 connection on one pod, and ClientIP affinity pins every
# NATed client to one pod for hours. Put an L7 balancer that speaks HTTP/2 in front of the
# headless Service below (deploy/haproxy.cfg, or Envoy/an ingress with per-request gRPC
# balancing); it skips pods whose /readyz says starting, draining or full. Scale on
# hmdposer_sessions_live and hmdposer_queued_ticks (docs/api.md#metrics), not on CPU alone.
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
      # flushes complete ticks, hands each session over with a `migrate` notice (its resume
      # token) and closes the streams, all within the drain time-out; clients reconnect
      # through the Service and resume on another replica.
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
            # Resume tokens signed with a key every replica holds, so that a session drained or
            # lost here continues on any of them (docs/api.md, "Resume").
            - {name: HMDPOSER_SESSION_KEY_FILE, value: /etc/hmdposer-session/key}
            # With a Redis the pods share, a crashed pod's sessions resume elsewhere too:
            # - {name: HMDPOSER_SNAPSHOT_STORE, value: "redis://hmdposer-redis:6379/0"}
            # Metrics and probes on a port the Service does not expose.
            - {name: HMDPOSER_ADMIN_ADDR, value: "0.0.0.0:9090"}
            # Below the default model's lowest measured knee on 2 cores (docs/performance.md).
            - {name: HMDPOSER_MAX_SESSIONS, value: "192"}
            # One model worker per core the pod may use.
            - {name: HMDPOSER_WORKERS, value: "2"}
          volumeMounts:
            - {name: api-keys, mountPath: /etc/hmdposer, readOnly: true}
            - {name: session-key, mountPath: /etc/hmdposer-session, readOnly: true}
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: http, containerPort: 8080}
            - {name: admin, containerPort: 9090}
          # A CPU request and no CPU limit: CFS throttling stalls a 60 Hz service mid-tick.
          resources:
            requests: {cpu: "2", memory: 512Mi}
            limits: {memory: 1Gi}
          securityContext:
            runAsNonRoot: true
            readOnlyRootFilesystem: true
            allowPrivilegeEscalation: false
            capabilities: {drop: [ALL]}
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
        # openssl rand -hex 32 > key
        # kubectl create secret generic hmdposer-session-key --from-file=key
        - name: session-key
          secret: {secretName: hmdposer-session-key}
---
# Headless: DNS returns every ready pod, for the L7 balancer (or a client-side balancer) to
# place sessions on; no kube-proxy connection balancing and no affinity.
apiVersion: v1
kind: Service
metadata:
  name: hmdposer
spec:
  clusterIP: None
  selector: {app: hmdposer}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
    - {name: http, port: 8080, targetPort: http}
---
# At most one replica down at a time for voluntary disruptions (node drains, upgrades).
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: hmdposer
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app: hmdposer}
---
# Scale on open sessions per pod (hmdposer_sessions_live, served to the HPA by the Prometheus
# Adapter rule in deploy/monitoring.yaml), not on CPU: a pod fills by sessions before its CPU
# average says so. The target sits below the readiness high-water mark (90% of 192 = 173), so
# new pods arrive before the balancer runs out of ready ones.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: hmdposer
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: hmdposer}
  minReplicas: 2
  maxReplicas: 20
  metrics:
    - type: Pods
      pods:
        metric: {name: hmdposer_sessions_live}
        target: {type: AverageValue, averageValue: "150"}
  behavior:
    # Scaling in ends the sessions of the pod removed (their clients reconnect elsewhere and
    # start over): slowly, one pod at a time.
    scaleDown:
      stabilizationWindowSeconds: 600
      policies: [{type: Pods, value: 1, periodSeconds: 300}]
