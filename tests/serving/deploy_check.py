#!/usr/bin/env python3
"""Checks of the deployment files (docker-compose.yml, deploy/).

  deploy_check.py compose   REPO   docker-compose config (skips without it)
  deploy_check.py k8s       REPO   kubectl kustomize deploy/k8s (skips without it)
  deploy_check.py structure REPO   offline structural checks, no YAML module

Exit 0 = pass, 1 = fail, 77 = skipped (ctest SKIP_RETURN_CODE). The tools:
Debian packages docker-compose and kubectl (the latter is not in Debian 12;
any kubectl with kustomize will do).
"""
import os
import re
import shutil
import subprocess
import sys

SKIP = 77
FAKE_IMAGE = "example.invalid/rcssserver:test"


def fail(message):
    print(f"FAIL: {message}")
    return 1


def compose_command():
    if shutil.which("docker-compose"):
        return ["docker-compose"]
    docker = shutil.which("docker")
    if docker and subprocess.run([docker, "compose", "version"], capture_output=True).returncode == 0:
        return [docker, "compose"]
    return None


def check_compose(repo):
    command = compose_command()
    if command is None:
        print("SKIP: no docker-compose (Debian package docker-compose) and no `docker compose`")
        return SKIP
    path = os.path.join(repo, "docker-compose.yml")
    env = dict(os.environ, RCSSSERVER_IMAGE=FAKE_IMAGE)
    result = subprocess.run(command + ["-f", path, "config"], capture_output=True, text=True,
                            env=env, cwd=repo, timeout=120)
    if result.returncode != 0:
        return fail(f"docker-compose config: {result.stderr.strip()}")
    out = result.stdout
    for needle in (FAKE_IMAGE, "brain:50051", "Dockerfile.brain", "Dockerfile.agent",
                   "--strategy_dir=/etc/ss2d/strategies", "/etc/ss2d/strategies"):
        if needle not in out:
            return fail(f"docker-compose config output lacks {needle!r}")
    env.pop("RCSSSERVER_IMAGE")
    result = subprocess.run(command + ["-f", path, "config"], capture_output=True, text=True,
                            env=env, cwd=repo, timeout=120)
    if result.returncode == 0 or "RCSSSERVER_IMAGE" not in result.stderr + result.stdout:
        return fail("without RCSSSERVER_IMAGE, docker-compose config must fail and name it")
    print("PASS: docker-compose config")
    return 0


def check_k8s(repo):
    kubectl = shutil.which("kubectl")
    if kubectl is None:
        print("SKIP: no kubectl (with kustomize); deploy_k8s_structure checks offline")
        return SKIP
    result = subprocess.run([kubectl, "kustomize", os.path.join(repo, "deploy", "k8s")],
                            capture_output=True, text=True, timeout=120)
    if result.returncode != 0:
        return fail(f"kubectl kustomize: {result.stderr.strip()}")
    out = result.stdout
    for kind in ("Deployment", "Service", "HorizontalPodAutoscaler", "ConfigMap"):
        if not re.search(rf"^kind: {kind}$", out, re.M):
            return fail(f"kustomize output has no {kind}")
    # The generated ConfigMap's hashed name is what the Deployment mounts.
    names = re.findall(r"^  name: (ss2d-strategies-\w+)$", out, re.M)
    deployments = [doc for doc in out.split("\n---\n") if re.search(r"^kind: Deployment$", doc, re.M)]
    if not names or not deployments or f"name: {names[0]}" not in deployments[0]:
        return fail("the Deployment does not mount the generated strategies ConfigMap")
    if "sessionAffinity: ClientIP" not in out:
        return fail("the Service lacks sessionAffinity: ClientIP")
    print("PASS: kubectl kustomize deploy/k8s")
    return 0


def top_level_keys(text, indent):
    """Keys at exactly `indent` spaces (a minimal YAML reading)."""
    pattern = re.compile(r"^" + " " * indent + r"([A-Za-z0-9_.-]+):")
    return [m.group(1) for line in text.splitlines() if (m := pattern.match(line))]


def section(text, key, indent):
    """The lines under `key:` at `indent`, up to the next key at that indent."""
    lines, inside = [], False
    for line in text.splitlines():
        if re.match(r"^" + " " * indent + r"[A-Za-z0-9_.-]+:", line):
            inside = line.strip().startswith(key + ":")
            continue
        if inside:
            lines.append(line)
    return "\n".join(lines)


def check_structure(repo):
    problems = []
    compose = open(os.path.join(repo, "docker-compose.yml")).read()
    if "\t" in compose:
        problems.append("docker-compose.yml has tabs")
    if top_level_keys(compose, 0) != ["services", "volumes"]:
        problems.append(f"docker-compose.yml top level is {top_level_keys(compose, 0)}")
    services = section(compose, "services", 0)
    names = top_level_keys(services, 2)
    for name in ("rcssserver", "brain", "left", "right"):
        if name not in names:
            problems.append(f"docker-compose.yml has no service {name}")
    rcss = section(services, "rcssserver", 2)
    if "${RCSSSERVER_IMAGE:?" not in rcss:
        problems.append("rcssserver's image is not ${RCSSSERVER_IMAGE:?...}")
    if "build:" in rcss:
        problems.append("rcssserver must not be built")
    for team in ("left", "right"):
        if '"--brain", "brain:50051"' not in section(services, team, 2):
            problems.append(f"team {team} does not use --brain brain:50051")
    for dockerfile in ("Dockerfile.brain", "Dockerfile.agent"):
        path = os.path.join(repo, "deploy", dockerfile)
        if not os.path.exists(path):
            problems.append(f"deploy/{dockerfile} is missing")
            continue
        text = open(path).read()
        stages = re.findall(r"^FROM (\S+)", text, re.M)
        if len(stages) < 2 or not all(s.startswith("debian:12") for s in stages):
            problems.append(f"{dockerfile}: want a multi-stage debian:12 build, got {stages}")
        if "COPY --from=build" not in text:
            problems.append(f"{dockerfile}: the runtime stage copies nothing from the build")

    k8s = os.path.join(repo, "deploy", "k8s")
    kustomization = open(os.path.join(k8s, "kustomization.yaml")).read()
    resources = re.findall(r"^  - (\S+\.yaml)$", section(kustomization, "resources", 0), re.M)
    if not resources:
        problems.append("kustomization.yaml lists no resources")
    kinds = {}
    for resource in resources:
        path = os.path.join(k8s, resource)
        if not os.path.exists(path):
            problems.append(f"kustomization resource {resource} is missing")
            continue
        text = open(path).read()
        if "\t" in text:
            problems.append(f"{resource} has tabs")
        kind = re.search(r"^kind: (\w+)$", text, re.M)
        if not re.search(r"^apiVersion: \S+$", text, re.M) or not kind:
            problems.append(f"{resource} lacks apiVersion or kind")
            continue
        kinds[kind.group(1)] = text
    for kind in ("Deployment", "Service", "HorizontalPodAutoscaler"):
        if kind not in kinds:
            problems.append(f"no {kind} among the resources")
    for generated in re.findall(r"^      - (\S+)$", section(kustomization, "configMapGenerator", 0),
                                re.M):
        if not os.path.exists(os.path.join(k8s, generated)):
            problems.append(f"configMapGenerator file {generated} is missing")
    deployment = kinds.get("Deployment", "")
    if 'prometheus.io/scrape: "true"' not in deployment:
        problems.append("the Deployment's pods lack the prometheus.io/scrape annotation")
    if "name: ss2d-strategies" not in deployment:
        problems.append("the Deployment does not mount the ss2d-strategies ConfigMap")
    if "--strategy_dir=/etc/ss2d/strategies" not in deployment:
        problems.append("the Deployment's brain does not load --strategy_dir=/etc/ss2d/strategies")
    # The ConfigMap's strategy files are copies of strategies/ (kustomize
    # cannot read outside deploy/k8s): every one listed, each identical.
    shipped = sorted(f for f in os.listdir(os.path.join(repo, "strategies"))
                     if f.endswith(".textproto"))
    generated = re.findall(r"^      - strategies/(\S+\.textproto)$",
                           section(kustomization, "configMapGenerator", 0), re.M)
    if sorted(generated) != shipped:
        problems.append(f"configMapGenerator lists {sorted(generated)}, strategies/ has {shipped}")
    for name in shipped:
        copy = os.path.join(k8s, "strategies", name)
        if not os.path.exists(copy) or open(copy).read() != open(
                os.path.join(repo, "strategies", name)).read():
            problems.append(f"deploy/k8s/strategies/{name} differs from strategies/{name} "
                            f"(cp strategies/*.textproto deploy/k8s/strategies/)")
    brain = section(services, "brain", 2)
    if "--strategy_dir=/etc/ss2d/strategies" not in brain or \
            "./strategies:/etc/ss2d/strategies" not in brain:
        problems.append("compose's brain does not mount ./strategies as its --strategy_dir")
    if "sessionAffinity: ClientIP" not in kinds.get("Service", ""):
        problems.append("the Service lacks sessionAffinity: ClientIP")
    if "name: ss2d-brain" not in section(kinds.get("HorizontalPodAutoscaler", ""), "spec", 0):
        problems.append("the HPA does not target ss2d-brain")
    for problem in problems:
        print(f"FAIL: {problem}")
    if not problems:
        print("PASS: structure of docker-compose.yml, deploy/Dockerfile.*, deploy/k8s")
    return 1 if problems else 0


def main(argv):
    if len(argv) != 3 or argv[1] not in ("compose", "k8s", "structure"):
        print(__doc__)
        return 2
    return {"compose": check_compose, "k8s": check_k8s, "structure": check_structure}[argv[1]](argv[2])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
