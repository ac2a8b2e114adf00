#!/usr/bin/env python3
"""Static check of everything in deploy/: parses every YAML file and checks the references between
objects (Service ports and selectors vs pods, volumes, Secrets and their keys, probe ports, the HPA
target, CUIK_* variables and flags vs the binaries' real options, Dockerfile COPY sources and
built targets, systemd ExecStart lines and example config keys).

    check_deploy.py SOURCE_DIR            exit 0 when clean, 1 with one line per problem
    check_deploy.py SOURCE_DIR --self-test  also checks that broken copies are caught
"""
import copy
import glob
import os
import re
import shlex
import sys

import yaml


class Repo:
    """What the sources define: executables, their flags and environment variables."""

    def __init__(self, src):
        self.src = src
        self.targets = {}  # executable -> folder holding its CMakeLists.txt
        for cml in glob.glob(os.path.join(src, "*", "CMakeLists.txt")):
            for name in re.findall(r"add_executable\(([\w-]+)\s", open(cml).read()):
                self.targets[name] = os.path.basename(os.path.dirname(cml))
        self.flags, self.envs = {}, {}
        for name, folder in self.targets.items():
            text = "".join(open(f).read() for f in glob.glob(os.path.join(src, folder, "*.cc")))
            flags = set(re.findall(r'add_option\("(?:-\w,)?--([\w-]+)"', text))
            flags |= set(re.findall(r'add_flag\("(?:-\w,)?--([\w-]+)"', text))
            flags |= set(re.findall(r'set_config\("--([\w-]+)"', text))
            self.flags[name] = flags
            self.envs[name] = set(re.findall(r'envname\("(CUIK_\w+)"\)', text))


def quantity(value, memory):
    """A Kubernetes CPU or memory quantity as a float (cores or bytes)."""
    s = str(value)
    units = {"Ki": 2**10, "Mi": 2**20, "Gi": 2**30, "Ti": 2**40, "k": 1e3, "M": 1e6, "G": 1e9, "m": 1e-3}
    for u, f in units.items():
        if s.endswith(u) and (memory or u == "m"):
            return float(s[: -len(u)]) * f
    return float(s)


class Checker:
    def __init__(self, repo):
        self.repo = repo
        self.errors = []

    def error(self, where, message):
        self.errors.append(f"{where}: {message}")

    # --- Kubernetes -------------------------------------------------------------------------
    def kubernetes(self, objects):
        by_kind = {}
        for path, obj in objects:
            by_kind.setdefault(obj.get("kind"), []).append((path, obj))
            for key in ("apiVersion", "kind", "metadata"):
                if key not in obj:
                    self.error(path, f"object without {key}")
        secrets = {o["metadata"]["name"]: o for _, o in by_kind.get("Secret", [])}
        workloads = by_kind.get("StatefulSet", []) + by_kind.get("Deployment", [])
        for path, w in workloads:
            self.workload(path, w, secrets, by_kind)
        for path, svc in by_kind.get("Service", []):
            self.service(path, svc, workloads)
        for path, hpa in by_kind.get("HorizontalPodAutoscaler", []):
            self.hpa(path, hpa, workloads)

    def workload(self, path, w, secrets, by_kind):
        name = f"{path}: {w['kind']} {w['metadata']['name']}"
        spec, pod = w["spec"], w["spec"]["template"]
        labels = pod["metadata"].get("labels", {})
        for k, v in spec["selector"]["matchLabels"].items():
            if labels.get(k) != v:
                self.error(name, f"selector {k}={v} does not match the pod labels")
        if w["kind"] == "StatefulSet":
            governing = [s for _, s in by_kind.get("Service", []) if s["metadata"]["name"] == spec.get("serviceName")]
            if not governing or governing[0]["spec"].get("clusterIP") != "None":
                self.error(name, f"serviceName {spec.get('serviceName')} is not a headless Service")
        volumes = {v["name"]: v for v in pod["spec"].get("volumes", [])}
        claims = {c["metadata"]["name"] for c in spec.get("volumeClaimTemplates", [])}
        for v in volumes.values():
            if "secret" in v:
                secret = secrets.get(v["secret"]["secretName"])
                if secret is None:
                    self.error(name, f"volume {v['name']} uses unknown Secret {v['secret']['secretName']}")
                    continue
                keys = set(secret.get("stringData", {})) | set(secret.get("data", {}))
                for item in v["secret"].get("items", []):
                    if item["key"] not in keys:
                        self.error(name, f"volume {v['name']}: Secret {secret['metadata']['name']} has no key {item['key']}")
        for c in pod["spec"]["containers"]:
            self.container(name, c, volumes, claims, secrets)

    def container(self, name, c, volumes, claims, secrets):
        where = f"{name} container {c['name']}"
        ports = {p["containerPort"] for p in c.get("ports", [])} | {p.get("name") for p in c.get("ports", [])}
        c["_ports"] = ports
        binary = c.get("command", [None])[0]
        if binary not in self.repo.targets:
            self.error(where, f"command {binary} is not a built executable")
        mounts = {}
        for m in c.get("volumeMounts", []):
            if m["name"] not in volumes and m["name"] not in claims:
                self.error(where, f"volumeMount {m['name']} has no volume")
            mounts[m["mountPath"]] = volumes.get(m["name"])
        for e in c.get("env", []):
            if binary in self.repo.envs and e["name"].startswith("CUIK_") and e["name"] not in self.repo.envs[binary]:
                self.error(where, f"{binary} reads no variable {e['name']}")
            ref = e.get("valueFrom", {}).get("secretKeyRef")
            if ref:
                secret = secrets.get(ref["name"])
                keys = set(secret.get("stringData", {})) | set(secret.get("data", {})) if secret else set()
                if ref["key"] not in keys:
                    self.error(where, f"env {e['name']}: no Secret {ref['name']} with key {ref['key']}")
            field = e.get("valueFrom", {}).get("resourceFieldRef")
            if field and field.get("containerName") != c["name"]:
                self.error(where, f"env {e['name']}: resourceFieldRef names container {field.get('containerName')}")
            value = str(e.get("value", ""))
            if value.startswith("/etc/"):  # a file: must come from a mounted Secret that holds it
                self.mounted_file(where, e["name"], value, mounts, secrets)
        for probe in ("livenessProbe", "readinessProbe", "startupProbe"):
            p = c.get(probe)
            if not p:
                continue
            for kind in ("grpc", "httpGet", "tcpSocket"):
                if kind in p and p[kind]["port"] not in ports:
                    self.error(where, f"{probe} port {p[kind]['port']} is not a container port")
        if binary == "cuik-coordinator" and not any(c.get(p, {}).get("grpc") for p in ("livenessProbe", "readinessProbe")):
            self.error(where, "the coordinator has no grpc.health.v1 probe")
        if binary == "cuik-coordinator":
            health = [e.get("value", "") for e in c.get("env", []) if e["name"] == "CUIK_HEALTH_LISTEN"]
            probe_port = c.get("readinessProbe", {}).get("grpc", {}).get("port")
            if not health or not health[0].endswith(f":{probe_port}"):
                self.error(where, f"the gRPC probe port {probe_port} is not where --health-listen serves")
        res = c.get("resources", {})
        for kind in ("cpu", "memory"):
            req, lim = res.get("requests", {}).get(kind), res.get("limits", {}).get(kind)
            if req is None or lim is None:
                self.error(where, f"no {kind} request and limit")
            elif quantity(req, kind == "memory") > quantity(lim, kind == "memory"):
                self.error(where, f"{kind} request {req} exceeds its limit {lim}")

    def mounted_file(self, where, var, value, mounts, secrets):
        for mount, volume in mounts.items():
            if value.startswith(mount.rstrip("/") + "/"):
                rel = value[len(mount.rstrip("/")) + 1:]
                if volume and "secret" in volume:
                    s = volume["secret"]
                    keys = [i["path"] for i in s["items"]] if "items" in s else list(
                        secrets.get(s["secretName"], {}).get("stringData", {}))
                    if rel not in keys:
                        self.error(where, f"env {var}={value}: volume {volume['name']} holds no {rel}")
                return
        self.error(where, f"env {var}={value} is under no volume mount")

    def service(self, path, svc, workloads):
        name = f"{path}: Service {svc['metadata']['name']}"
        selector = svc["spec"].get("selector", {})
        pods = [w for _, w in workloads
                if all(w["spec"]["template"]["metadata"].get("labels", {}).get(k) == v for k, v in selector.items())]
        if not pods:
            self.error(name, f"selector {selector} matches no pod template")
            return
        for port in svc["spec"]["ports"]:
            target = port.get("targetPort", port["port"])
            for w in pods:
                if not any(target in c.get("_ports", ()) for c in w["spec"]["template"]["spec"]["containers"]):
                    self.error(name, f"targetPort {target} is no container port of {w['metadata']['name']}")

    def hpa(self, path, hpa, workloads):
        name = f"{path}: HorizontalPodAutoscaler {hpa['metadata']['name']}"
        ref = hpa["spec"]["scaleTargetRef"]
        match = [w for _, w in workloads if w["kind"] == ref["kind"] and w["metadata"]["name"] == ref["name"]]
        if not match:
            self.error(name, f"scaleTargetRef {ref['kind']}/{ref['name']} does not exist")
            return
        for m in hpa["spec"].get("metrics", []):
            if m.get("type") == "Resource":
                res = m["resource"]["name"]
                for c in match[0]["spec"]["template"]["spec"]["containers"]:
                    if res not in c.get("resources", {}).get("requests", {}):
                        self.error(name, f"scales on {res} but container {c['name']} requests no {res}")

    # --- Compose ----------------------------------------------------------------------------
    def compose(self, path, doc):
        services = doc.get("services", {})
        volumes = set((doc.get("volumes") or {}).keys())
        built = {s.get("image") for s in services.values() if "build" in s}
        listen_port = {}
        for name, s in services.items():
            where = f"{path}: service {name}"
            if s.get("image") not in built:
                self.error(where, f"image {s.get('image')} is built by no service")
            binary = (s.get("command") or [None])[0]
            if binary not in self.repo.targets:
                self.error(where, f"command {binary} is not a built executable")
            env = s.get("environment", {})
            for var in env:
                if binary in self.repo.envs and var not in self.repo.envs[binary]:
                    self.error(where, f"{binary} reads no variable {var}")
            if "CUIK_LISTEN" in env:
                listen_port[name] = env["CUIK_LISTEN"].rsplit(":", 1)[1]
            for v in s.get("volumes", []):
                source = v.split(":")[0]
                if not source.startswith((".", "/")) and source not in volumes:
                    self.error(where, f"volume {source} is not declared")
            for dep in s.get("depends_on", {}):
                if dep not in services:
                    self.error(where, f"depends_on unknown service {dep}")
            build = s.get("build")
            if build:
                dockerfile = os.path.join(os.path.dirname(path), build["context"], build["dockerfile"])
                if not os.path.isfile(dockerfile):
                    self.error(where, f"build Dockerfile {dockerfile} does not exist")
        for name, s in services.items():
            target = s.get("environment", {}).get("CUIK_COORDINATOR")
            if target:
                host, port = target.rsplit(":", 1)
                if listen_port.get(host) != port:
                    self.error(f"{path}: service {name}", f"CUIK_COORDINATOR {target} is no coordinator's listen port")

    # --- Dockerfile -------------------------------------------------------------------------
    def dockerfile(self, path):
        src = self.repo.src
        text = open(path).read().replace("\\\n", " ")
        collected = set()
        presets = open(os.path.join(src, "CMakePresets.json")).read()
        options = open(os.path.join(src, "CMakeLists.txt")).read()
        for line in text.splitlines():
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            if words[0] == "COPY" and not any(w.startswith("--from") for w in words):
                for source in words[1:-1]:
                    if not os.path.exists(os.path.join(src, source)):
                        self.error(path, f"COPY source {source} does not exist")
            if words[0] == "RUN":
                for preset in re.findall(r"--preset (\w+)", line):
                    if f'"name": "{preset}"' not in presets:
                        self.error(path, f"CMake preset {preset} does not exist")
                for opt in re.findall(r"-D(CUIK_\w+)=", line):
                    if f"option({opt} " not in options:
                        self.error(path, f"-D{opt} is no option of CMakeLists.txt")
                for target in re.findall(r"--target ([\w -]+?)(?:&&|$)", line):
                    for t in target.split():
                        if t not in self.repo.targets:
                            self.error(path, f"build target {t} does not exist")
                if "collect-runtime.sh" in line:
                    for binary in re.findall(r"build/([\w-]+)/([\w-]+)", line):
                        if self.repo.targets.get(binary[1]) != binary[0]:
                            self.error(path, f"build/{binary[0]}/{binary[1]} is no executable built there")
                        collected.add(binary[1])
            if words[0] in ("CMD", "ENTRYPOINT"):
                binary = yaml.safe_load(line[len(words[0]):])[0]
                if binary not in collected:
                    self.error(path, f"{words[0]} {binary} is not among the collected binaries {sorted(collected)}")
        if "FROM debian:bookworm-slim" not in text:
            self.error(path, "the runtime stage is not debian:bookworm-slim")

    # --- systemd and example configs --------------------------------------------------------
    def systemd(self, path):
        for line in open(path):
            if line.startswith("ExecStart="):
                args = shlex.split(line.split("=", 1)[1])
                binary = os.path.basename(args[0])
                if binary not in self.repo.targets:
                    self.error(path, f"ExecStart {binary} is not a built executable")
                    continue
                for a in args[1:]:
                    if a.startswith("--") and a[2:] not in self.repo.flags[binary]:
                        self.error(path, f"{binary} has no flag {a}")
                for conf in (a for a in args if a.startswith("/etc/cuik/") and a.endswith(".conf")):
                    example = os.path.join(self.repo.src, "deploy", "config", os.path.basename(conf))
                    if not os.path.isfile(example):
                        self.error(path, f"no example {example} for {conf}")
                    else:
                        self.config(example, binary)

    def config(self, path, binary):
        for n, line in enumerate(open(path), 1):
            line = line.split("#", 1)[0].strip()
            if line:
                key = line.split("=", 1)[0].strip()
                if key not in self.repo.flags[binary]:
                    self.error(f"{path}:{n}", f"{binary} has no option {key}")


def load_yaml(path):
    with open(path) as f:
        return [d for d in yaml.safe_load_all(f) if d is not None]


def check(src, mutate=None):
    repo = Repo(src)
    c = Checker(repo)
    deploy = os.path.join(src, "deploy")
    objects = []
    for path in sorted(glob.glob(os.path.join(deploy, "k8s", "*.yaml"))):
        try:
            docs = load_yaml(path)
        except yaml.YAMLError as e:
            c.error(path, f"YAML: {e}")
            continue
        if os.path.basename(path) != "kustomization.yaml":
            objects += [(os.path.relpath(path, src), d) for d in docs]
        else:
            for r in docs[0]["resources"]:
                if not os.path.isfile(os.path.join(deploy, "k8s", r)):
                    c.error(path, f"resource {r} does not exist")
    compose_path = os.path.join(deploy, "docker", "compose.yaml")
    compose = load_yaml(compose_path)[0]
    if mutate:
        mutate(objects, compose)
    c.kubernetes(objects)
    c.compose(compose_path, compose)
    c.dockerfile(os.path.join(deploy, "docker", "Dockerfile"))
    for unit in sorted(glob.glob(os.path.join(deploy, "systemd", "*.service"))):
        c.systemd(unit)
    if "python3-yaml" not in open(os.path.join(deploy, "install-deps.sh")).read():
        c.error("deploy/install-deps.sh", "does not install python3-yaml, which this check needs")
    return c.errors, len(objects)


def find(objects, kind, name=None):
    return next(o for _, o in objects if o["kind"] == kind and (name is None or o["metadata"]["name"] == name))


def container(objects, kind):
    return find(objects, kind)["spec"]["template"]["spec"]["containers"][0]


def named(items, name):
    return next(i for i in items if i["name"] == name)


# Each mutation breaks one reference; the check must report it.
MUTATIONS = {
    "service targetPort": lambda o, c: find(o, "Service", "cuik-coordinator")["spec"]["ports"][0].update(targetPort="grpcx"),
    "service selector": lambda o, c: find(o, "Service", "cuik-coordinator")["spec"]["selector"].update({"app.kubernetes.io/name": "x"}),
    "pod labels": lambda o, c: find(o, "Deployment")["spec"]["template"]["metadata"]["labels"].update({"app.kubernetes.io/name": "x"}),
    "secret name": lambda o, c: named(find(o, "StatefulSet")["spec"]["template"]["spec"]["volumes"], "tls")["secret"].update(secretName="nope"),
    "secret key": lambda o, c: named(container(o, "Deployment")["env"], "CUIK_TOKEN")["valueFrom"]["secretKeyRef"].update(key="nope"),
    "volume mount": lambda o, c: named(container(o, "StatefulSet")["volumeMounts"], "data").update(name="nope"),
    "hpa target": lambda o, c: find(o, "HorizontalPodAutoscaler")["spec"]["scaleTargetRef"].update(name="nope"),
    "probe port": lambda o, c: container(o, "StatefulSet")["livenessProbe"]["grpc"].update(port=7079),
    "env name": lambda o, c: named(container(o, "StatefulSet")["env"], "CUIK_LISTEN").update(name="CUIK_LISTN"),
    "resource limit": lambda o, c: container(o, "Deployment")["resources"]["limits"].update(memory="1Mi"),
    "compose volume": lambda o, c: c["services"]["coordinator"].update(volumes=["other:/var/lib/cuik"]),
    "compose coordinator": lambda o, c: c["services"]["worker"]["environment"].update(CUIK_COORDINATOR="coord:7070"),
}


def main():
    src = os.path.abspath(sys.argv[1])
    errors, n = check(src)
    for e in errors:
        print(e)
    if "--self-test" in sys.argv:
        for what, mutate in MUTATIONS.items():
            broken, _ = check(src, lambda o, c: mutate(o, c))
            if len(broken) <= len(errors):
                print(f"self-test: a broken {what} went unnoticed")
                errors.append(what)
    print(f"check_deploy: {n} Kubernetes objects, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
