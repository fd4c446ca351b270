#!/usr/bin/env python3
"""Checks the hosted-CI workflow (.github/workflows/ci.yml): it runs .ci/run and nothing else of
its own, in a debian:12 container: the Linux suites and the Windows build, in one job (.ci/run)
or in two (.ci/run linux, .ci/run windows); each job uploads its suites' test-artifacts folder
when it fails, and nothing is cached (a cache could hide a missing install step).

  check_workflow.py WORKFLOW             exit 0 if WORKFLOW passes, 1 with the reasons if not
  check_workflow.py --self-test WORKFLOW WORKFLOW must pass, and each of a set of broken copies
                                         of it must be refused, each for its own reason

Needs PyYAML (Debian: python3-yaml, installed by tools/install-deps.sh).
"""
import copy
import sys

try:
    import yaml
except ImportError:
    print("check_workflow: PyYAML is missing (Debian: python3-yaml; tools/install-deps.sh installs it)")
    sys.exit(1)

# The only actions a step may use: the checkout, and the upload of a failure's artifacts.
ALLOWED_ACTIONS = ("actions/checkout@", "actions/upload-artifact@")
CI_RUN = {".ci/run", "./.ci/run", "bash .ci/run"}
# What each part of .ci/run tests, and where its failed comparisons leave their images.
PARTS = {"linux": "the Linux suites", "windows": "the Windows build"}
ARTIFACTS = {"linux": "build/test-artifacts", "windows": "build-windows/build/test-artifacts"}


def ci_run_parts(command):
    """The parts a step's command runs (.ci/run [linux|windows]), or None if it is not .ci/run."""
    words = command.split()
    for n in (1, 2):
        if " ".join(words[:n]) in CI_RUN:
            rest = words[n:]
            if not rest:
                return set(PARTS)
            if len(rest) == 1 and rest[0] in PARTS:
                return {rest[0]}
    return None


def keys_anywhere(node, path=""):
    """Every mapping key of the document, with where it is."""
    if isinstance(node, dict):
        for key, value in node.items():
            where = f"{path}.{key}" if path else str(key)
            yield str(key), where
            yield from keys_anywhere(value, where)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from keys_anywhere(value, f"{path}[{i}]")


def problems(workflow):
    """What is wrong with the parsed workflow, as sentences; empty when it passes."""
    found = []
    if not isinstance(workflow, dict):
        return ["the file is not a YAML mapping"]
    # PyYAML reads the key `on` as the boolean true (YAML 1.1).
    if "on" not in workflow and True not in workflow:
        found.append("no trigger (on:)")
    jobs = workflow.get("jobs")
    if not isinstance(jobs, dict) or not jobs:
        return found + ["no jobs"]
    covered = set()
    for name, job in jobs.items():
        container = job.get("container")
        image = container.get("image") if isinstance(container, dict) else container
        if image != "debian:12":
            found.append(f"job {name}: runs in {image!r}, not in the container debian:12")
        steps = job.get("steps") or []
        ran = set()
        uploaded = set()
        for i, step in enumerate(steps):
            label = f"job {name}, step {i + 1} ({step.get('name', 'unnamed')})"
            if "run" in step:
                command = " ".join(str(step["run"]).split())
                parts = ci_run_parts(command)
                if parts is None:
                    found.append(f"{label}: runs {command!r}; the only command is .ci/run [linux|windows]")
                else:
                    ran |= parts
            uses = str(step.get("uses", ""))
            if uses and not uses.startswith(ALLOWED_ACTIONS):
                found.append(f"{label}: uses {uses}; only actions/checkout and actions/upload-artifact are allowed")
            if uses.startswith("actions/upload-artifact@"):
                paths = str((step.get("with") or {}).get("path", "")).split()
                condition = str(step.get("if", ""))
                wanted = [ARTIFACTS[p] for p in sorted(ran)]
                if not ran:
                    found.append(f"{label}: uploads before .ci/run has run")
                elif not any(w in paths for w in wanted):
                    found.append(f"{label}: uploads {' '.join(paths)!r}, not {' and '.join(wanted)}")
                elif "failure()" not in condition:
                    found.append(f"{label}: uploads {' '.join(paths)} with if: {condition!r}, not if: failure()")
                else:
                    uploaded |= {p for p in ran if ARTIFACTS[p] in paths}
        for part in sorted(ran - uploaded):
            found.append(f"job {name}: no step uploads {ARTIFACTS[part]} when the run fails "
                         "(actions/upload-artifact, if: failure())")
        covered |= ran
    for part in sorted(set(PARTS) - covered):
        found.append(f"no step runs .ci/run for {PARTS[part]} (.ci/run or .ci/run {part})")
    for key, where in keys_anywhere(workflow):
        if "cache" in key.lower():
            found.append(f"{where}: a cache setting; nothing may be cached")
    text = yaml.safe_dump(workflow)
    if "actions/cache" in text:
        found.append("actions/cache is named; nothing may be cached")
    return found


def broken_copies(workflow):
    """(what is broken, the workflow with it) for each property the check must hold."""
    def job(w):
        return next(iter(w["jobs"].values()))

    def steps(w):
        return job(w)["steps"]

    def upload(w):
        return next(s for s in steps(w) if str(s.get("uses", "")).startswith("actions/upload-artifact@"))

    def variant(change):
        w = copy.deepcopy(workflow)
        change(w)
        return w

    yield "another container", variant(lambda w: job(w).update(container="ubuntu:22.04")), "debian:12"
    yield "no container", variant(lambda w: job(w).pop("container")), "debian:12"
    yield "a command of its own", variant(
        lambda w: steps(w).insert(1, {"name": "deps", "run": "apt-get install -y cmake"})), "the only command"
    yield "no .ci/run", variant(
        lambda w: w["jobs"][next(iter(w["jobs"]))].update(steps=[s for s in steps(w) if "run" not in s])), \
        "no step runs .ci/run"
    yield "a cache step", variant(lambda w: steps(w).insert(
        1, {"uses": "actions/cache@v4", "with": {"path": "build", "key": "k"}})), "actions/cache"
    yield "a cache input", variant(lambda w: steps(w).insert(
        0, {"uses": "actions/setup-python@v5", "with": {"cache": "pip"}})), "nothing may be cached"
    yield "the upload always", variant(lambda w: upload(w).pop("if")), "if: failure()"
    yield "the upload of another folder", variant(
        lambda w: upload(w)["with"].update(path="build/Testing")), "not build/test-artifacts"
    yield "no Windows job", variant(lambda w: w["jobs"].pop("windows")), "no step runs .ci/run for the Windows build"
    yield "the Windows job's upload of the Linux folder", variant(
        lambda w: w["jobs"]["windows"]["steps"][-1]["with"].update(path="build/test-artifacts")), \
        "not build-windows/build/test-artifacts"
    yield "a part that does not exist", variant(
        lambda w: w["jobs"]["windows"]["steps"][1].update(run="bash .ci/run macos")), "the only command"
    yield "no upload", variant(
        lambda w: w["jobs"][next(iter(w["jobs"]))].update(
            steps=[s for s in steps(w) if "upload-artifact" not in str(s.get("uses", ""))])), \
        "no step uploads"


def main(argv):
    self_test = len(argv) == 3 and argv[1] == "--self-test"
    if len(argv) != 2 and not self_test:
        print("usage: check_workflow.py [--self-test] WORKFLOW.yml")
        return 2
    path = argv[-1]
    try:
        with open(path, encoding="utf-8") as f:
            workflow = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        print(f"{path}: cannot read: {e}")
        return 1
    found = problems(workflow)
    for p in found:
        print(f"{path}: {p}")
    if found:
        return 1
    print(f"{path}: runs .ci/run (the Linux suites and the Windows build) in debian:12, uploads "
          "each job's test-artifacts on failure, caches nothing")
    if not self_test:
        return 0
    failures = 0
    for what, broken, reason in broken_copies(workflow):
        said = problems(broken)
        if any(reason in p for p in said):
            print(f"refused, as it must be: {what} ({'; '.join(said)})")
        else:
            print(f"NOT REFUSED for its reason ('{reason}'): {what} ({'; '.join(said) or 'passed'})")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
