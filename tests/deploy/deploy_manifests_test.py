#!/usr/bin/python3
"""Checks that the Dockerfile, deploy/docker-compose.yml and deploy/k8s/*.yaml agree.

usage: deploy_manifests_test.py SOURCE_DIR [BUILD_DIR]

No Docker engine or cluster is needed: the files are parsed (python3-yaml)
and compared with each other and with what grasp_server/grasp_client accept.
When the binaries exist (BUILD_DIR, default SOURCE_DIR/build), the
ConfigMap's and compose's settings are also given to a real grasp_server,
whose health is then asked exactly as the compose healthcheck does, and the
compose client job's flags are checked against `grasp_client analyze --help`.
Prints one line per check and "N passed, M failed"; exits 1 on any failure.
"""

import glob
import os
import re
import shlex
import signal
import subprocess
import sys
import urllib.request

try:
    import yaml
except ImportError:  # pragma: no cover
    print("deploy_manifests_test: python3-yaml is missing (apt-get install python3-yaml)")
    sys.exit(1)

PORT = 50051
METRICS_PATH = "/metrics"
SERVER_BIN = "/usr/local/bin/grasp_server"
CLIENT_BIN = "/usr/local/bin/grasp_client"
SAMPLE_IN_IMAGE = "/usr/local/share/clawplan/sample"
APP_LABEL = "app.kubernetes.io/name"

SRC = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else os.path.join(SRC, "build"))
SERVER_EXE = os.path.join(BUILD, "bin", "grasp_server")
CLIENT_EXE = os.path.join(BUILD, "bin", "grasp_client")

passed = 0
failed = 0


def check(name, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
        print("PASS  " + name)
    else:
        failed += 1
        print("FAIL  " + name + (": " + detail if detail else ""))
    return ok


def rel(path):
    return os.path.relpath(path, SRC)


def port_of(address):
    m = re.search(r":(\d+)$", str(address))
    return int(m.group(1)) if m else None


# ---------------------------------------------------------------- grasp_server's variables
def server_env_names():
    """CLAWPLAN_* names grasp_server accepts: from --help if built, else from the source."""
    from_source = set()
    cfg = os.path.join(SRC, "server", "server_config.cc")
    with open(cfg) as f:
        text = f.read()
    table = re.search(r"kFlags\[\]\s*=\s*\{(.*?)\n\};", text, re.S)
    for flag in re.findall(r'\{\s*"([a-z0-9-]+)"\s*,', table.group(1) if table else ""):
        if flag != "help":
            from_source.add("CLAWPLAN_" + flag.upper().replace("-", "_"))
    check("server_config.cc: flag table parsed", len(from_source) >= 5, "found %s" % sorted(from_source))
    if os.access(SERVER_EXE, os.X_OK):
        out = subprocess.run([SERVER_EXE, "--help"], capture_output=True, text=True, timeout=30)
        from_help = set(re.findall(r"env (CLAWPLAN_[A-Z0-9_]+)", out.stdout))
        check("grasp_server --help exits 0 and lists CLAWPLAN_* variables",
              out.returncode == 0 and len(from_help) >= 5, "rc %d" % out.returncode)
        check("grasp_server --help and server_config.cc list the same variables",
              from_help == from_source,
              "only in --help: %s; only in source: %s" % (sorted(from_help - from_source), sorted(from_source - from_help)))
        return from_help, "grasp_server --help"
    print("note: %s not built; CLAWPLAN_* names taken from %s" % (rel(SERVER_EXE), rel(cfg)))
    return from_source, rel(cfg)


KNOWN_ENV, ENV_SOURCE = server_env_names()


def check_env_names(where, names):
    unknown = sorted(n for n in names if n not in KNOWN_ENV)
    check("%s: every CLAWPLAN_* variable is one grasp_server accepts" % where, not unknown,
          "%s not in %s" % (unknown, ENV_SOURCE))


def check_env_text(path):
    """Also the commented examples: every CLAWPLAN_ word in the file must exist."""
    with open(path) as f:
        names = set(re.findall(r"\bCLAWPLAN_[A-Z0-9_]*[A-Z0-9]\b", f.read()))
    names.discard("CLAWPLAN_BUILD_DIR")  # deploy/build.sh's variable, not the server's
    check_env_names(rel(path) + " (text, comments included)", names)


# ---------------------------------------------------------------- Dockerfile
dockerfile = os.path.join(SRC, "Dockerfile")
with open(dockerfile) as f:
    docker_lines = [l.strip() for l in re.sub(r"\\\n", " ", f.read()).splitlines()]
instr = [(l.split(None, 1)[0].upper(), l.split(None, 1)[1] if " " in l else "")
         for l in docker_lines if l and not l.startswith("#")]
runtime = instr[max(i for i, (k, v) in enumerate(instr) if k == "FROM"):]


def docker_args(kind):
    return [v for k, v in runtime if k == kind]


check("Dockerfile: EXPOSE %d" % PORT, any(str(PORT) in v.split() or "%d/tcp" % PORT in v.split()
                                          for v in docker_args("EXPOSE")), str(docker_args("EXPOSE")))
copies = " ".join(docker_args("COPY"))
for binary in (SERVER_BIN, CLIENT_BIN):
    check("Dockerfile: runtime stage installs %s" % binary,
          any(v.split()[-1] == binary for v in docker_args("COPY")), str(docker_args("COPY")))
entry = docker_args("ENTRYPOINT")
check("Dockerfile: ENTRYPOINT is %s" % SERVER_BIN, bool(entry) and yaml.safe_load(entry[-1]) == [SERVER_BIN], str(entry))
env_lines = " ".join(docker_args("ENV"))
m = re.search(r"CLAWPLAN_LISTEN[= ](\S+)", env_lines)
check("Dockerfile: ENV CLAWPLAN_LISTEN on 0.0.0.0:%d" % PORT, m is not None and m.group(1) == "0.0.0.0:%d" % PORT, env_lines)
check_env_names("Dockerfile ENV", re.findall(r"\b(CLAWPLAN_[A-Z0-9_]+)[= ]", env_lines))
hc = docker_args("HEALTHCHECK")
hc_cmd = yaml.safe_load(hc[-1].split("CMD", 1)[1].strip()) if hc and "CMD" in hc[-1] else []
check("Dockerfile: HEALTHCHECK runs grasp_client health on 127.0.0.1:%d" % PORT,
      hc_cmd[:2] == [CLIENT_BIN, "health"] and "--server" in hc_cmd
      and hc_cmd[hc_cmd.index("--server") + 1] == "127.0.0.1:%d" % PORT, str(hc_cmd))
m = re.search(r"useradd .*--uid (\d+).* (\S+)$", " ".join(docker_args("RUN")))
image_uid = int(m.group(1)) if m else None
user = docker_args("USER")
check("Dockerfile: non-root USER created with a fixed uid",
      image_uid is not None and image_uid != 0 and bool(user) and user[-1] in (m.group(2), str(image_uid)), str(user))
m = re.search(r"deploy/sample\s+(\S+)", copies)
check("Dockerfile: deploy/sample copied to %s" % SAMPLE_IN_IMAGE, m is not None and m.group(1) == SAMPLE_IN_IMAGE, copies)

# ---------------------------------------------------------------- docker-compose.yml
compose_path = os.path.join(SRC, "deploy", "docker-compose.yml")
with open(compose_path) as f:
    compose = yaml.safe_load(f)
check_env_text(compose_path)
services = compose.get("services", {})
server = services.get("server", {})
build = server.get("build", {})
check("compose: server builds the repository's Dockerfile",
      isinstance(build, dict) and os.path.realpath(os.path.join(SRC, "deploy", build.get("context", ""), build.get("dockerfile", "Dockerfile"))) == os.path.realpath(dockerfile),
      str(build))


def env_dict(env):
    if isinstance(env, list):
        out = {}
        for item in env:
            k, _, v = str(item).partition("=")
            out[k] = v if "=" in str(item) else None
        return out
    return dict(env or {})


def compose_default(value):
    """'${X:-4}' -> '4' (what compose gives without an override); None stays None."""
    if value is None:
        return None
    return re.sub(r"\$\{[A-Z0-9_]+:?-([^}]*)\}", r"\1", str(value))


server_env = env_dict(server.get("environment"))
check_env_names("compose server environment", [k for k in server_env if k.startswith("CLAWPLAN_")])
for name in ("CLAWPLAN_COMPUTE_THREADS", "CLAWPLAN_WORKERS", "CLAWPLAN_QUEUE",
             "CLAWPLAN_MAX_POINTS", "CLAWPLAN_TOKEN"):
    check("compose: server configurable through %s" % name, name in server_env)
check("compose: CLAWPLAN_TOKEN optional (no value: passed through only when set; an empty token is refused)",
      server_env.get("CLAWPLAN_TOKEN", None) is None, repr(server_env.get("CLAWPLAN_TOKEN")))
empty = [k for k, v in server_env.items() if v is not None and compose_default(v) == ""]
check("compose: no CLAWPLAN_* variable defaults to an empty value", not empty, str(empty))
check("compose: CLAWPLAN_LISTEN 0.0.0.0:%d" % PORT, compose_default(server_env.get("CLAWPLAN_LISTEN")) == "0.0.0.0:%d" % PORT)
ports = [str(p) for p in server.get("ports", [])]
check("compose: server publishes port %d" % PORT,
      any(p.split("/")[0].split(":")[-1] == str(PORT) and p.split("/")[0].split(":")[-2] == str(PORT) for p in ports if ":" in p), str(ports))
compose_metrics = compose_default(server_env.get("CLAWPLAN_METRICS_LISTEN"))
if compose_metrics is not None:
    mport = port_of(compose_metrics)
    check("compose: CLAWPLAN_METRICS_LISTEN on 0.0.0.0:PORT (published by compose), apart from %d" % PORT,
          re.match(r"0\.0\.0\.0:\d+$", compose_metrics) is not None and mport != PORT, compose_metrics)
    published = [p for p in ports if p.split("/")[0].split(":")[-1] == str(mport)]
    check("compose: metrics port %s published on the host's loopback only (no token on it)" % mport,
          published == ["127.0.0.1:%d:%d" % (mport, mport)], str(ports))
hc_test = (server.get("healthcheck") or {}).get("test", [])
check("compose: healthcheck is grasp_client health --server 127.0.0.1:%d" % PORT,
      hc_test[:1] == ["CMD"] and os.path.basename(str(hc_test[1:2] and hc_test[1])) == "grasp_client"
      and hc_test[2:3] == ["health"] and "--server" in hc_test
      and hc_test[hc_test.index("--server") + 1] == "127.0.0.1:%d" % PORT, str(hc_test))
for v in server.get("volumes", []) or []:
    check("compose: server volume %s read-only" % v, str(v).endswith(":ro"))
jobs = {n: s for n, s in services.items() if n != "server"}
check("compose: an example client job service exists", len(jobs) >= 1, str(list(services)))
for name, job in jobs.items():
    ep = job.get("entrypoint")
    ep = ep if isinstance(ep, list) else shlex.split(str(ep or ""))
    check("compose %s: entrypoint is grasp_client" % name, len(ep) == 1 and ep[0] in (CLIENT_BIN, "grasp_client"), str(ep))
    cmd = job.get("command")
    cmd = [str(c) for c in (cmd if isinstance(cmd, list) else shlex.split(str(cmd or "")))]
    target = cmd[cmd.index("--server") + 1] if "--server" in cmd and cmd.index("--server") + 1 < len(cmd) else ""
    check("compose %s: --server is the server service on port %d" % (name, PORT), target == "server:%d" % PORT, target)
    dep = (job.get("depends_on") or {})
    check("compose %s: depends_on server condition service_healthy" % name,
          isinstance(dep, dict) and (dep.get("server") or {}).get("condition") == "service_healthy", str(dep))
    check("compose %s: same image as the server" % name,
          job.get("image") is not None and job.get("image") == server.get("image"), "%s vs %s" % (job.get("image"), server.get("image")))
    files = [c for c in cmd if c.startswith(SAMPLE_IN_IMAGE + "/")]
    for f_ in files:
        check("compose %s: %s is bundled (deploy/sample/%s)" % (name, f_, f_[len(SAMPLE_IN_IMAGE) + 1:]),
              os.path.isfile(os.path.join(SRC, "deploy", "sample", f_[len(SAMPLE_IN_IMAGE) + 1:])))
    check("compose %s: analyses the bundled wall in mm" % name,
          cmd[:1] == ["analyze"] and SAMPLE_IN_IMAGE + "/rock_fracture_izok.xyz" in cmd
          and "--units" in cmd and cmd[cmd.index("--units") + 1] == "mm", str(cmd))
    if os.access(CLIENT_EXE, os.X_OK) and cmd[:1] == ["analyze"]:
        out = subprocess.run([CLIENT_EXE, "analyze", "x", "--server", "a:1", "--help"],
                             capture_output=True, text=True, timeout=30)
        known = set(re.findall(r"^\s+(--[a-z0-9-]+)", out.stdout + out.stderr, re.M))
        unknown = [c for c in cmd if c.startswith("--") and c not in known]
        check("compose %s: every flag is one grasp_client analyze --server accepts" % name,
              len(known) > 10 and not unknown, "unknown %s" % unknown)

# ---------------------------------------------------------------- k8s manifests
k8s_dir = os.path.join(SRC, "deploy", "k8s")
docs = []
for path in sorted(glob.glob(os.path.join(k8s_dir, "*.yaml"))):
    check_env_text(path)
    with open(path) as f:
        for d in yaml.safe_load_all(f):
            if d:
                docs.append((os.path.basename(path), d))
by_kind = {}
for fname, d in docs:
    by_kind.setdefault(d.get("kind"), []).append((fname, d))
for kind in ("Deployment", "Service", "HorizontalPodAutoscaler", "PodDisruptionBudget", "ConfigMap", "Secret"):
    check("k8s: a %s manifest exists" % kind, kind in by_kind, str(sorted(k for k in by_kind if k)))
for fname, d in docs:
    if d.get("kind") != "Kustomization":
        check("k8s %s: %s has apiVersion, kind, metadata.name" % (fname, d.get("kind")),
              bool(d.get("apiVersion")) and bool((d.get("metadata") or {}).get("name")))


def one(kind):
    return by_kind.get(kind, [(None, {})])[0][1]


deploy = one("Deployment")
# The clients' Service is service.yaml's; an example may add others (metrics).
svc = next((d for f, d in by_kind.get("Service", []) if f == "service.yaml"), {})
hpa = one("HorizontalPodAutoscaler")
pdb = one("PodDisruptionBudget")
cms = {d["metadata"]["name"]: d for _, d in by_kind.get("ConfigMap", [])}
secrets = {d["metadata"]["name"]: (f, d) for f, d in by_kind.get("Secret", [])}
spec = deploy.get("spec", {})
pod = spec.get("template", {}).get("spec", {})
pod_labels = spec.get("template", {}).get("metadata", {}).get("labels", {})
containers = pod.get("containers", [])
check("k8s Deployment: one container", len(containers) == 1, str(len(containers)))
c = containers[0] if containers else {}


def subset(sel, labels):
    return bool(sel) and all(labels.get(k) == v for k, v in sel.items())


check("k8s Deployment: selector matches the pod template labels", subset(spec.get("selector", {}).get("matchLabels"), pod_labels))
check("k8s Service: selector matches the Deployment's pods", subset(svc.get("spec", {}).get("selector"), pod_labels))
check("k8s PDB: selector matches the Deployment's pods", subset(pdb.get("spec", {}).get("selector", {}).get("matchLabels"), pod_labels))
check("k8s PDB: selector equals the Deployment's selector",
      pdb.get("spec", {}).get("selector", {}).get("matchLabels") == spec.get("selector", {}).get("matchLabels"))
ref = hpa.get("spec", {}).get("scaleTargetRef", {})
check("k8s HPA: scaleTargetRef is the Deployment",
      ref.get("kind") == "Deployment" and ref.get("name") == deploy.get("metadata", {}).get("name")
      and ref.get("apiVersion") == deploy.get("apiVersion"), str(ref))
app = pod_labels.get(APP_LABEL)
for kind, d in (("Deployment", deploy), ("Service", svc), ("HPA", hpa), ("PDB", pdb)):
    check("k8s %s: label %s=%s" % (kind, APP_LABEL, app), app is not None and d.get("metadata", {}).get("labels", {}).get(APP_LABEL) == app)
metrics = hpa.get("spec", {}).get("metrics", [])
check("k8s HPA: scales on CPU utilisation",
      any(m.get("type") == "Resource" and m.get("resource", {}).get("name") == "cpu" for m in metrics), str(metrics))
check("k8s HPA: minReplicas >= 2 (so the PDB can allow a disruption)",
      hpa.get("spec", {}).get("minReplicas", 1) >= 2 and hpa["spec"].get("maxReplicas", 0) >= hpa["spec"]["minReplicas"])
check("k8s Deployment: no fixed replicas (the HPA owns the count)", "replicas" not in spec)
pdb_min = pdb.get("spec", {}).get("minAvailable")
check("k8s PDB: minAvailable below the HPA's minReplicas",
      isinstance(pdb_min, int) and pdb_min < hpa.get("spec", {}).get("minReplicas", 0) or isinstance(pdb_min, str), str(pdb_min))

# binary and port
check("k8s Deployment: runs %s" % SERVER_BIN, c.get("command", [SERVER_BIN])[:1] == [SERVER_BIN], str(c.get("command")))
cports = c.get("ports", [])
port_names = {p.get("name"): p.get("containerPort") for p in cports}
check("k8s Deployment: containerPort %d named grpc" % PORT, port_names.get("grpc") == PORT, str(cports))
check("k8s Deployment: container ports grpc and (optionally) metrics only",
      set(port_names) <= {"grpc", "metrics"} and len(port_names) == len(cports), str(cports))
sports = svc.get("spec", {}).get("ports", [])
check("k8s Service: port %d" % PORT, [p.get("port") for p in sports] == [PORT], str(sports))
for p in sports:
    t = p.get("targetPort", p.get("port"))
    check("k8s Service: targetPort %r is the container's port %d" % (t, PORT), t == PORT or port_names.get(t) == PORT)
check("k8s Service: headless (clusterIP: None)", svc.get("spec", {}).get("clusterIP") == "None")

# probes: native gRPC health
for probe in ("readinessProbe", "livenessProbe"):
    p = c.get(probe)
    check("k8s Deployment: %s is a gRPC health probe on %d" % (probe, PORT),
          isinstance(p, dict) and (p.get("grpc") or {}).get("port") == PORT
          and not any(k in p for k in ("httpGet", "tcpSocket", "exec")), str(p))
if "startupProbe" in c:
    p = c["startupProbe"]
    check("k8s Deployment: startupProbe is a gRPC health probe on %d" % PORT,
          (p.get("grpc") or {}).get("port") == PORT and not any(k in p for k in ("httpGet", "tcpSocket", "exec")), str(p))

# environment
env = {e["name"]: e for e in c.get("env", [])}
check("k8s Deployment: CLAWPLAN_LISTEN=0.0.0.0:%d" % PORT, env.get("CLAWPLAN_LISTEN", {}).get("value") == "0.0.0.0:%d" % PORT)
check_env_names("k8s Deployment env", [n for n in env if n.startswith("CLAWPLAN_")])
for n, e in env.items():
    ref_ = (e.get("valueFrom") or {}).get("secretKeyRef")
    if ref_:
        s = secrets.get(ref_.get("name"))
        check("k8s Deployment env %s: Secret %s key %s exists in an example and is optional" % (n, ref_.get("name"), ref_.get("key")),
              s is not None and ref_.get("key") in (s[1].get("stringData") or {}).keys() | (s[1].get("data") or {}).keys()
              and ref_.get("optional") is True)
cm_refs = [e["configMapRef"]["name"] for e in c.get("envFrom", []) if "configMapRef" in e]
check("k8s Deployment: env from a ConfigMap", bool(cm_refs) and all(n in cms for n in cm_refs), "%s vs %s" % (cm_refs, list(cms)))
cm_env = {}
for n in cm_refs:
    cm_env.update((cms.get(n) or {}).get("data") or {})
check_env_names("k8s ConfigMap data", list(cm_env))

# metrics: the ConfigMap's address, the container port, the pod annotations
# and the ServiceMonitor example name the same port
metrics_listen = cm_env.get("CLAWPLAN_METRICS_LISTEN")
check("k8s ConfigMap: CLAWPLAN_METRICS_LISTEN on 0.0.0.0:PORT", re.match(r"0\.0\.0\.0:\d+$", str(metrics_listen)) is not None,
      str(metrics_listen))
METRICS_PORT = port_of(metrics_listen)
check("k8s: the metrics port %s is not the gRPC port" % METRICS_PORT, METRICS_PORT not in (None, PORT))
check("k8s Deployment: containerPort named metrics is CLAWPLAN_METRICS_LISTEN's port %s" % METRICS_PORT,
      port_names.get("metrics") == METRICS_PORT, str(cports))
annotations = spec.get("template", {}).get("metadata", {}).get("annotations", {}) or {}
check("k8s Deployment: pod annotations prometheus.io/scrape \"true\", port \"%s\", path %s" % (METRICS_PORT, METRICS_PATH),
      annotations.get("prometheus.io/scrape") == "true" and annotations.get("prometheus.io/port") == str(METRICS_PORT)
      and annotations.get("prometheus.io/path") == METRICS_PATH, str(annotations))
check("k8s Deployment: every pod annotation value is a string",
      all(isinstance(v, str) for v in annotations.values()), str(annotations))
monitors = by_kind.get("ServiceMonitor", [])
check("k8s: one ServiceMonitor, in an example file (its CRD may be missing)",
      len(monitors) == 1 and "example" in monitors[0][0], str([f for f, _ in monitors]))
if monitors:
    mfile, monitor = monitors[0]
    check("k8s %s: ServiceMonitor is monitoring.coreos.com/v1" % mfile, monitor.get("apiVersion") == "monitoring.coreos.com/v1")
    msel = (monitor.get("spec", {}).get("selector") or {}).get("matchLabels") or {}
    chosen = [(f, d) for f, d in by_kind.get("Service", []) if subset(msel, d.get("metadata", {}).get("labels", {}))]
    check("k8s %s: the ServiceMonitor selects exactly one Service, in the same file" % mfile,
          len(chosen) == 1 and chosen[0][0] == mfile, str([(f, d["metadata"]["name"]) for f, d in chosen]))
    eps = monitor.get("spec", {}).get("endpoints", [])
    check("k8s %s: the ServiceMonitor scrapes one endpoint at %s" % (mfile, METRICS_PATH),
          len(eps) == 1 and eps[0].get("path", METRICS_PATH) == METRICS_PATH, str(eps))
    if len(chosen) == 1 and len(eps) == 1:
        msvc = chosen[0][1]
        check("k8s %s: the metrics Service selects the Deployment's pods" % mfile,
              subset(msvc.get("spec", {}).get("selector"), pod_labels))
        mports = {p.get("name"): p for p in msvc.get("spec", {}).get("ports", [])}
        target = (mports.get(eps[0].get("port")) or {}).get("targetPort")
        check("k8s %s: the endpoint's port %r is the container's metrics port %s" % (mfile, eps[0].get("port"), METRICS_PORT),
              target == METRICS_PORT or port_names.get(target) == METRICS_PORT, str(mports))
check("k8s ConfigMap: every value a non-empty string",
      all(isinstance(v, str) and v != "" for v in cm_env.values()), str(cm_env))
for name in ("CLAWPLAN_COMPUTE_THREADS", "CLAWPLAN_COMPUTE_NICE", "CLAWPLAN_QUEUE",
             "CLAWPLAN_MAX_POINTS"):
    check("k8s ConfigMap: sets %s" % name, name in cm_env)
grace = float(cm_env.get("CLAWPLAN_SHUTDOWN_GRACE_S", 30))
check("k8s Deployment: terminationGracePeriodSeconds > CLAWPLAN_SHUTDOWN_GRACE_S (%g)" % grace,
      pod.get("terminationGracePeriodSeconds", 30) > grace, str(pod.get("terminationGracePeriodSeconds")))

# resources
res = c.get("resources", {})
check("k8s Deployment: cpu and memory requests and limits",
      all(k in res.get(s, {}) for s in ("requests", "limits") for k in ("cpu", "memory")), str(res))


def cpu(v):
    v = str(v)
    return float(v[:-1]) / 1000 if v.endswith("m") else float(v)


if "cpu" in res.get("limits", {}) and "CLAWPLAN_WORKERS" in cm_env:
    threads = int(cm_env.get("CLAWPLAN_THREADS_PER_REQUEST", 0))
    check("k8s: CLAWPLAN_THREADS_PER_REQUEST set (0 = every core of the node, ignoring the CPU limit)", threads > 0)
    check("k8s: CLAWPLAN_WORKERS x threads-per-request <= the CPU limit",
          int(cm_env["CLAWPLAN_WORKERS"]) * max(threads, 1) <= cpu(res["limits"]["cpu"]) + 1e-9)

# security
psc = pod.get("securityContext", {})
csc = c.get("securityContext", {})
uid = csc.get("runAsUser", psc.get("runAsUser"))
check("k8s Deployment: runAsNonRoot", csc.get("runAsNonRoot", psc.get("runAsNonRoot")) is True)
check("k8s Deployment: runAsUser is the image's user (%s)" % image_uid, uid == image_uid and uid != 0, str(uid))
check("k8s Deployment: no privilege escalation", csc.get("allowPrivilegeEscalation") is False)

# TLS volume
vols = {v["name"]: v for v in pod.get("volumes", [])}
secret_vols = [v for v in vols.values() if "secret" in v]
check("k8s Deployment: TLS from a Secret as an optional volume",
      any(v["secret"].get("optional") is True and v["secret"].get("secretName") in secrets for v in secret_vols), str(secret_vols))
for m_ in c.get("volumeMounts", []):
    check("k8s Deployment: mount %s read-only and backed by a volume" % m_.get("mountPath"),
          m_.get("readOnly") is True and m_.get("name") in vols)
for fname, s in secrets.values():
    text = yaml.safe_dump(s)
    check("k8s %s: Secret %s holds placeholder values only, clearly marked" % (fname, s["metadata"]["name"]),
          "REPLACE-ME" in text and "example" in fname.lower()
          and all("REPLACE-ME" in str(v) for v in (s.get("stringData") or {}).values()) and not s.get("data"))
if "tls" in (secrets.get("grasp-planner-tls") or ("", {}))[1].get("type", "tls"):
    mounts = [m_.get("mountPath") for m_ in c.get("volumeMounts", [])]
    with open(os.path.join(k8s_dir, "configmap.yaml")) as f:
        paths = re.findall(r"CLAWPLAN_TLS_[A-Z_]+:\s*\"?([^\"\s]+)", f.read())
    check("k8s ConfigMap: the (commented) TLS paths lie under the Secret's mount",
          bool(paths) and all(any(p.startswith(mp.rstrip("/") + "/") for mp in mounts) for p in paths), "%s vs %s" % (paths, mounts))

# kustomization
kust = by_kind.get("Kustomization")
if kust:
    listed = kust[0][1].get("resources", [])
    manifests = sorted(os.path.basename(p) for p in glob.glob(os.path.join(k8s_dir, "*.yaml"))
                       if os.path.basename(p) not in ("kustomization.yaml",) and "example" not in os.path.basename(p))
    check("k8s kustomization.yaml: lists every manifest except the Secret example", sorted(listed) == manifests, "%s vs %s" % (listed, manifests))

# README
readme = os.path.join(k8s_dir, "README.md")
text = open(readme).read() if os.path.exists(readme) else ""
svc_name = svc.get("metadata", {}).get("name", "?")
check("k8s README.md: documents dns:///%s.<ns>.svc.cluster.local:%d with round_robin" % (svc_name, PORT),
      ("dns:///%s.<ns>.svc.cluster.local:%d" % (svc_name, PORT)) in text and "round_robin" in text)
check("k8s README.md: mentions a gRPC-aware proxy and --workers vs HPA",
      "Envoy" in text and "Linkerd" in text and "--workers" in text and "HPA" in text)

# ---------------------------------------------------------------- the real binaries, if built
def run_server(env_settings, label):
    """Start grasp_server with these settings (listening on a free local port), ask its
    health as the compose healthcheck does, then SIGTERM it and expect exit 0."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("CLAWPLAN_")}
    env.update({k: v for k, v in env_settings.items() if v is not None})
    env["CLAWPLAN_LISTEN"] = "127.0.0.1:0"
    metrics = env.get("CLAWPLAN_METRICS_LISTEN")
    if metrics:
        env["CLAWPLAN_METRICS_LISTEN"] = "127.0.0.1:0"  # the manifests' port may be taken here
    proc = subprocess.Popen([SERVER_EXE], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        first = proc.stdout.readline().strip()
        m = re.match(r"listening on (\S+)", first)
        if m is None:
            try:
                rc = proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                rc = proc.wait()
            check("%s: grasp_server starts with these settings" % label, False,
                  "exit %s, stdout %r, stderr: %s" % (rc, first, proc.stderr.read().strip()))
            return None
        check("%s: grasp_server starts with these settings" % label, True)
        address = m.group(1)
        if metrics:
            second = proc.stdout.readline().strip()
            mm = re.match(r"metrics on (http://\S+/metrics)$", second)
            text = ""
            if mm:
                try:
                    with urllib.request.urlopen(mm.group(1), timeout=10) as answer:
                        text = answer.read().decode()
                except OSError as e:
                    text = repr(e)
            check("%s: grasp_server serves /metrics (second stdout line %r)" % (label, second),
                  "# TYPE clawplan_build_info gauge" in text, text[:200])
        hc = [CLIENT_EXE if a in (CLIENT_BIN, "grasp_client") else a for a in hc_test[1:]]
        hc[hc.index("--server") + 1] = address
        r = subprocess.run(hc, capture_output=True, text=True, timeout=30)
        check("%s: the compose healthcheck command reports SERVING" % label, r.returncode == 0, r.stdout + r.stderr)
        return address, proc
    except Exception as e:  # pragma: no cover
        check("%s: grasp_server run" % label, False, repr(e))
        return None


def stop(proc, label):
    proc.send_signal(signal.SIGTERM)
    try:
        rc = proc.wait(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        rc = "timeout"
    check("%s: SIGTERM -> clean exit 0" % label, rc == 0, str(rc))


if os.access(SERVER_EXE, os.X_OK) and os.access(CLIENT_EXE, os.X_OK):
    got = run_server(cm_env, "k8s ConfigMap")
    if got:
        stop(got[1], "k8s ConfigMap")
    compose_env = {k: compose_default(v) for k, v in server_env.items()}
    got = run_server(compose_env, "compose defaults")
    if got:
        address, proc = got
        for name, job in jobs.items():
            cmd = job.get("command")
            cmd = [str(x) for x in (cmd if isinstance(cmd, list) else shlex.split(str(cmd)))]
            cmd = [os.path.join(SRC, "deploy", "sample") + x[len(SAMPLE_IN_IMAGE):] if x.startswith(SAMPLE_IN_IMAGE + "/") else x for x in cmd]
            cmd[cmd.index("--server") + 1] = address
            r = subprocess.run([CLIENT_EXE] + cmd + ["--quiet"], capture_output=True, text=True, timeout=300)
            check("compose %s: the job's command succeeds against the server" % name, r.returncode == 0,
                  "rc %d: %s" % (r.returncode, r.stderr.strip()))
        stop(proc, "compose defaults")
else:
    print("note: %s or %s not built; skipped running them" % (rel(SERVER_EXE), rel(CLIENT_EXE)))

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
