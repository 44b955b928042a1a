# Monitoring for deploy/kubernetes.yaml with the Prometheus Operator and Prometheus Adapter.
# The PodMonitor scrapes each pod's admin port (/metrics there, not on the public port); the
# Adapter rule turns hmdposer_sessions_live into the per-pod metric the HPA scales on.
apiVersion: monitoring.coreos.com/v1
kind: PodMonitor
metadata:
  name: hmdposer
spec:
  selector:
    matchLabels: {app: hmdposer}
  podMetricsEndpoints:
    - {port: admin, path: /metrics, interval: 15s}
---
# Merge into the Adapter's own config (its chart's `rules.custom`), or mount as its config.
apiVersion: v1
kind: ConfigMap
metadata:
  name: hmdposer-adapter-rules
data:
  config.yaml: |
    rules:
      - seriesQuery: 'hmdposer_sessions_live{namespace!="",pod!=""}'
        resources:
          overrides:
            namespace: {resource: namespace}
            pod: {resource: pod}
        name: {matches: "^hmdposer_sessions_live$", as: "hmdposer_sessions_live"}
        metricsQuery: 'sum(<<.Series>>{<<.LabelMatchers>>}) by (<<.GroupBy>>)'
