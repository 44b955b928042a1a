"""Checks of deploy/kubernetes.yaml without a cluster: every object against the Kubernetes API
schema (kubernetes-validate from PyPI, which ships the schemas; strict: no unknown fields),
the objects hang together (selectors, port names), every HMDPOSER_* variable is one
`hmdposer serve` documents, the grace period outlasts preStop plus the drain, and the
placement rules of issue #15 hold (no ClientIP affinity, no CPU limit, a locked-down
container).

Run: python3 -m pytest -q tools/deploy"""

import pathlib
import re

import kubernetes_validate
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]


def documents(name="kubernetes.yaml"):
    with open(ROOT / "deploy" / name) as f:
        return [d for d in yaml.safe_load_all(f) if d]


def monitoring(kind):
    (found,) = [d for d in documents("monitoring.yaml") if d["kind"] == kind]
    return found


def by_kind(kind):
    found = [d for d in documents() if d["kind"] == kind]
    assert found, f"no {kind} in deploy/kubernetes.yaml"
    return found


def deployment():
    (found,) = by_kind("Deployment")
    return found


def container():
    (found,) = deployment()["spec"]["template"]["spec"]["containers"]
    return found


def documented_env_vars():
    """Every HMDPOSER_* variable in docs/api.md's configuration table."""
    text = (ROOT / "docs/api.md").read_text()
    return set(re.findall(r"`(HMDPOSER_[A-Z0-9_]+)`", text))


# The Kubernetes version the manifests are checked against.
KUBERNETES = "1.37.0"


def test_every_object_matches_the_kubernetes_schema():
    for doc in documents() + [monitoring("ConfigMap")]:
        assert doc["metadata"]["name"], doc
        kubernetes_validate.validate(doc, KUBERNETES, strict=True)


def served_metrics():
    """The metric names the server registers (src/service/metrics.rs)."""
    text = (ROOT / "src/service/metrics.rs").read_text()
    return set(re.findall(r'"(hmdposer_[a-z_]+)"', text))


def test_the_autoscaler_and_the_monitors_name_what_exists():
    (hpa,) = by_kind("HorizontalPodAutoscaler")
    assert hpa["spec"]["scaleTargetRef"]["name"] == deployment()["metadata"]["name"]
    (metric,) = hpa["spec"]["metrics"]
    name = metric["pods"]["metric"]["name"]
    assert name in served_metrics(), name
    env = {e["name"]: e.get("value") for e in container()["env"]}
    high_water = 0.9 * int(env["HMDPOSER_MAX_SESSIONS"])
    target = float(metric["pods"]["target"]["averageValue"])
    assert target < high_water, "pods would go unready before the autoscaler adds one"
    rules = yaml.safe_load(monitoring("ConfigMap")["data"]["config.yaml"])["rules"]
    assert any(rule["name"]["as"] == name for rule in rules), "no adapter rule for the HPA"
    ports = {p["name"] for p in container()["ports"]}
    pod_monitor = monitoring("PodMonitor")
    labels = deployment()["spec"]["template"]["metadata"]["labels"]
    assert pod_monitor["spec"]["selector"]["matchLabels"].items() <= labels.items()
    for endpoint in pod_monitor["spec"]["podMetricsEndpoints"]:
        assert endpoint["port"] in ports, endpoint


def test_selectors_match_the_pods():
    labels = deployment()["spec"]["template"]["metadata"]["labels"]
    assert deployment()["spec"]["selector"]["matchLabels"].items() <= labels.items()
    for service in by_kind("Service"):
        assert service["spec"]["selector"].items() <= labels.items()
    for budget in by_kind("PodDisruptionBudget"):
        assert budget["spec"]["selector"]["matchLabels"].items() <= labels.items()


def test_probes_and_services_name_declared_ports():
    ports = {p["name"] for p in container()["ports"]}
    for probe in ("readinessProbe", "livenessProbe", "startupProbe"):
        assert container()[probe]["httpGet"]["port"] in ports, probe
    for service in by_kind("Service"):
        for port in service["spec"]["ports"]:
            assert port["targetPort"] in ports, port
    annotations = deployment()["spec"]["template"]["metadata"]["annotations"]
    scraped = int(annotations["prometheus.io/port"])
    assert scraped in {p["containerPort"] for p in container()["ports"]}


def test_every_variable_is_a_documented_flag():
    documented = documented_env_vars()
    assert len(documented) > 20, "docs/api.md's table was not found"
    for env in container()["env"]:
        assert env["name"] in documented, env["name"]


def test_the_grace_period_outlasts_prestop_and_the_drain():
    spec = deployment()["spec"]["template"]["spec"]
    args = container()["args"]
    drain = float(args[args.index("--drain-timeout-s") + 1])
    pre_stop = container()["lifecycle"]["preStop"]["sleep"]["seconds"]
    assert spec["terminationGracePeriodSeconds"] > pre_stop + drain


def test_every_mounted_volume_is_declared_and_every_file_variable_mounted():
    spec = deployment()["spec"]["template"]["spec"]
    volumes = {v["name"] for v in spec["volumes"]}
    mounts = container()["volumeMounts"]
    assert {m["name"] for m in mounts} <= volumes
    for env in container()["env"]:
        if env["value"].startswith("/"):
            assert any(env["value"].startswith(m["mountPath"] + "/") for m in mounts), env


def test_replicas_share_a_session_key_so_drained_sessions_migrate():
    names = {env["name"] for env in container()["env"]}
    assert "HMDPOSER_SESSION_KEY_FILE" in names


def test_sessions_are_placed_by_an_l7_balancer_not_pinned():
    for service in by_kind("Service"):
        assert service["spec"].get("sessionAffinity", "None") == "None"
        assert service["spec"].get("clusterIP") == "None", "headless, for the balancer"


def test_no_cpu_limit_and_a_locked_down_container():
    resources = container()["resources"]
    assert "cpu" in resources["requests"]
    assert "cpu" not in resources.get("limits", {}), "CFS throttling stalls ticks"
    security = container()["securityContext"]
    assert security["runAsNonRoot"] and security["readOnlyRootFilesystem"]
    assert security["allowPrivilegeEscalation"] is False
    assert security["capabilities"]["drop"] == ["ALL"]


def documented_metrics():
    """Every metric name in docs/api.md's metrics table (without label sets)."""
    text = (ROOT / "docs/api.md").read_text()
    return set(re.findall(r"^\| `([a-z_]+)(?:\{[^`]*\})?` \|", text, re.MULTILINE))


def test_the_dashboard_plots_only_documented_metrics():
    import json

    dashboard = json.loads((ROOT / "deploy/grafana-dashboard.json").read_text())
    documented = documented_metrics()
    assert "hmdposer_sessions_live" in documented, "docs/api.md's metrics table was not found"
    plotted = set()
    for panel in dashboard["panels"]:
        assert panel["targets"], panel["title"]
        for target in panel["targets"]:
            names = re.findall(r"\b((?:hmdposer|process)_[a-z_]+)", target["expr"])
            assert names, target["expr"]
            for name in names:
                # Histograms are queried by their series, counters' documented names
                # already end in _total.
                base = re.sub(r"_(bucket|sum|count)$", "", name)
                assert base in documented, f"{panel['title']}: {name} is not in docs/api.md"
                plotted.add(base)
    # The signals an operator of long-lived sessions needs are all there.
    for needed in [
        "hmdposer_sessions_live",
        "hmdposer_latency_seconds",
        "hmdposer_sessions_resumed_total",
        "hmdposer_snapshots_skipped_total",
    ]:
        assert needed in plotted, needed


def test_the_image_script_builds_the_dockerfile_with_podman(tmp_path):
    """deploy/build-image.sh against a stand-in podman that records its arguments: the real
    one needs the base images from a registry this machine cannot reach."""
    import os
    import subprocess

    recorded = tmp_path / "args"
    fake = tmp_path / "podman"
    fake.write_text(f'#!/bin/sh\nprintf "%s\\n" "$@" > {recorded}\n')
    fake.chmod(0o755)
    env = dict(os.environ, PATH=f"{tmp_path}:{os.environ['PATH']}")
    version = re.search(r'^version = "(.*)"$', (ROOT / "Cargo.toml").read_text(), re.M)[1]
    run = subprocess.run([str(ROOT / "deploy/build-image.sh")], cwd=tmp_path, env=env,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    args = recorded.read_text().split("\n")
    assert args[0] == "build"
    assert args[args.index("-f") + 1] == str(ROOT / "deploy/Dockerfile")
    assert args[args.index("-t") + 1] == f"hmdposer:{version}"
    assert args[-2] == str(ROOT)
    # Without podman: a clear message, not a shell error.
    bare = dict(os.environ, PATH="/usr/bin:/bin")
    if not any(pathlib.Path(d, "podman").exists() for d in ("/usr/bin", "/bin")):
        run = subprocess.run([str(ROOT / "deploy/build-image.sh")], env=bare,
                             capture_output=True, text=True)
        assert run.returncode == 1 and "apt install podman" in run.stderr
