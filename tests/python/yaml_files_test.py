#!/usr/bin/env python3
"""Every YAML file twbmr writes, read by PyYAML (a YAML 1.1 reader, as many
users have): numbers load as numbers, never as strings, and the gains a tuning
started from read back equal to the job's own decimal literals.

Run by ctest: yaml_files_test.py TWBMR_EXE SOURCE_DIR WORK_DIR
"""
import math
import pathlib
import shutil
import subprocess
import sys

import yaml


def looks_numeric(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def strings_that_look_numeric(node, path=""):
    """Paths of string values that a reader should have taken as numbers."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from strings_that_look_numeric(value, f"{path}.{key}" if path else str(key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from strings_that_look_numeric(value, f"{path}[{i}]")
    elif isinstance(node, str) and looks_numeric(node):
        yield f"{path} = {node!r}"


def twbmr(exe, source, *args):
    run = subprocess.run([exe, *args], cwd=source, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"twbmr {' '.join(args)} failed ({run.returncode}): {run.stderr}")


def main():
    exe, source, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    # One of each kind twbmr writes, made now by this build.
    twbmr(exe, source, "tune", "tests/data/tune_small.yaml", "--quiet", "--no-report", "--out", str(work / "tune"))
    twbmr(exe, source, "identify", "configs/identify.yaml", "--out", str(work / "identified.yaml"))
    shutil.copy(source / "configs/paper.yaml", work / "paper.yaml")
    (work / "regression.yaml").write_text(
        "records:\n  - name: start\n    job: paper.yaml\n"
        "    cost: {scenarios: [balance], terms: {settle_all: 1}}\n"
        "    recorded: {cost: 0}\n    tolerance: {rel: 1e-9, abs: 0}\n")
    twbmr(exe, source, "check", str(work / "regression.yaml"), "--update")
    files = [work / "tune/gains.yaml", work / "identified.yaml", work / "regression.yaml"]
    files += sorted((source / "reports").rglob("*.yaml")) + [source / "configs/regression.yaml"]

    failures = []
    for f in files:
        doc = yaml.safe_load(f.read_text())
        failures += [f"{f}: {p}" for p in strings_that_look_numeric(doc)]

    # The start of a tuning is the job's gains: equal, bit for bit, to the
    # decimal literals of the job as Python reads them.
    tuned = yaml.safe_load((work / "tune/gains.yaml").read_text())
    job = yaml.safe_load((source / "tests/data/tune_small.yaml").read_text())
    for name, literal in job["gains"].items():
        written = tuned["start_gains"][name]
        if not isinstance(written, float) or written != float(literal):
            failures.append(f"start_gains.{name}: wrote {written!r}, the job says {literal!r}")
    identified = yaml.safe_load((work / "identified.yaml").read_text())
    for name, estimate in identified["parameters"].items():
        if not all(isinstance(estimate[k], float) and math.isfinite(estimate[k]) for k in ("value", "std")):
            failures.append(f"identified.yaml: parameters.{name}: {estimate!r}")

    for line in failures:
        print(line)
    print(f"{len(files)} files read with PyYAML {yaml.__version__}: {len(failures)} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
