"""Fixtures shared by the Python tests (run by ctest through pytest).

ctest sets TWBMR_EXE (the CLI), TWBMR_SOURCE (the project) and PYTHONPATH
(build/python, where `import twbmr` is found).
"""
import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def source():
    return pathlib.Path(os.environ["TWBMR_SOURCE"])


@pytest.fixture(scope="session")
def cli(source):
    """Runs the CLI from the project's folder; returns the CompletedProcess."""
    exe = os.environ["TWBMR_EXE"]

    def run(*args, check=True):
        done = subprocess.run([exe, *map(str, args)], cwd=source, capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"twbmr {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
        return done

    return run


def read_csv_columns(path):
    """The columns of a CSV as float arrays, parsed by Python (exact for
    shortest round-trip decimals)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[i]) for r in body]) for i, name in enumerate(header)}


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))
