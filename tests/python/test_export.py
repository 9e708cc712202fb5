"""`twbmr export`: a ROS 2 parameter file read by a YAML 1.1 reader (PyYAML),
JSON read by Python's json, each value the gain file's or the job's to the
bit. (The C++ header is compiled by tests/io/export_header_test.cc.)"""
import json
import math
import os
import subprocess

import pytest
import yaml

from conftest import same_bits

GAINS = "tests/data/export/gains.yaml"
JOB = "tests/data/export/job.yaml"
GAIN_NAMES = ["kx", "kbeta", "c1", "c2", "c3", "c4", "c5", "k1", "k2", "k3", "k4", "gamma", "zeta"]
PLANT_NAMES = ["D", "L", "R", "m_p", "m_w", "J", "K", "I_A", "I_B", "I_C", "g", "c"]
PLANT_DEFAULTS = {"D": 0.6, "L": 0.5, "R": 0.15, "m_p": 27.0, "m_w": 2.0, "J": 0.0225, "K": 0.015, "I_A": 0.005,
                  "I_B": 0.005, "I_C": 0.002, "g": 9.81, "c": 0.7}


def expected_parameters(source):
    """What the exported parameters must be, from the two files as PyYAML
    reads them: the gains and options of the gain file over the job's."""
    gains = yaml.safe_load((source / GAINS).read_text())
    job = yaml.safe_load((source / JOB).read_text())
    p = dict(gains["gains"])
    p.update({k: job["controller"][k] for k in ["type", "Ts", "q1", "p1", "q2", "p2", "torque_limit"]})
    p.update(gains["controller"])
    # The filter: the gain file's cutoffs, and each one's coefficient for the job's Ts.
    p["lowpass_a"] = {ch: 1 - math.exp(-2 * math.pi * f * p["Ts"]) for ch, f in p["lowpass"].items()}
    p["plant"] = {**PLANT_DEFAULTS, **gains["plant"]}
    # The loop the set was tuned against: this job has neither sensors nor a motor lag.
    assert "sensors" not in job and "actuator" not in job
    assert "uncertainty" not in job
    p["tuned_against"] = {"delay": 0, "lag": 0.0,
                          "bias": {ch: 0.0 for ch in ["x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot"]},
                          "drift": {"bias_alpha": 0.0, "delay": 0, "lag": 0.0}}
    return p


def exported(cli, tmp_path, fmt, *extra):
    out = tmp_path / f"out.{fmt}"
    cli("export", GAINS, "--job", JOB, "--format", fmt, "--out", out, *extra)
    return out.read_text()


def assert_equal_bits(got, want, path=""):
    assert set(got) == set(want), path
    for key, value in want.items():
        if isinstance(value, dict):
            assert_equal_bits(got[key], value, f"{path}{key}.")
        elif isinstance(value, float):
            assert isinstance(got[key], float), f"{path}{key} read as {type(got[key]).__name__}"
            assert same_bits(got[key], value), f"{path}{key}: {got[key]!r} != {value!r}"
        else:
            assert got[key] == value and type(got[key]) is type(value), f"{path}{key}"


def test_ros2_parameters_read_back_bit_for_bit_by_pyyaml(source, cli, tmp_path):
    tree = yaml.safe_load(exported(cli, tmp_path, "ros2", "--node", "balancer"))
    assert list(tree) == ["balancer"] and list(tree["balancer"]) == ["ros__parameters"]
    params = tree["balancer"]["ros__parameters"]
    assert_equal_bits(params, expected_parameters(source))
    assert list(params)[:13] == GAIN_NAMES
    # Every gain and option a ROS 2 double parameter is a float, not a string or an int.
    for name in GAIN_NAMES + ["Ts", "eps", "boundary_layer", "torque_limit"]:
        assert isinstance(params[name], float), name


def test_json_is_the_same_tree(source, cli, tmp_path):
    text = exported(cli, tmp_path, "json")
    tree = json.loads(text)  # strict JSON: no NaN, no Infinity
    assert_equal_bits(tree["twbmr_controller"]["ros__parameters"], expected_parameters(source))
    assert tree == yaml.safe_load(exported(cli, tmp_path, "ros2"))


def test_plant_option_replaces_the_tuned_plant(source, cli, tmp_path):
    params = yaml.safe_load(exported(cli, tmp_path, "ros2", "--plant", "configs/robot_identified.yaml"))
    identified = yaml.safe_load((source / "configs/robot_identified.yaml").read_text())["plant"]
    assert_equal_bits(params["twbmr_controller"]["ros__parameters"]["plant"], identified)


def test_no_torque_limit_leaves_the_key_out(source, cli, tmp_path):
    # The paper job has torque_limit: null.
    out = tmp_path / "paper.json"
    cli("export", "reports/paper/gains.yaml", "--format", "json", "--out", out)
    params = json.loads(out.read_text())["twbmr_controller"]["ros__parameters"]
    assert "torque_limit" not in params and params["boundary_layer"] == 0.0


def test_the_tuned_job_is_found_and_its_hash_checked(source, cli, tmp_path):
    done = cli("export", "reports/robot/gains.yaml", "--format", "ros2")
    assert "the job the set was tuned on" in done.stdout
    # A gain file whose recorded job hash no longer matches: exit 2, nothing written.
    moved = tmp_path / "gains.yaml"
    moved.write_text((source / "reports/robot/gains.yaml").read_text().replace("job_hash: fnv1a64:", "job_hash: fnv1a64:0"))
    out = tmp_path / "never.yaml"
    done = cli("export", moved, "--format", "ros2", "--out", out, check=False)
    assert done.returncode == 2 and "has changed since the set was tuned" in done.stderr
    assert not out.exists()


def test_the_tuned_job_is_found_from_any_folder(source, tmp_path):
    """The gain file names its job relative to where tune ran: export finds it
    from the gain file's folder up, wherever it is run from."""
    exe = os.environ["TWBMR_EXE"]
    done = subprocess.run([exe, "export", str(source / "reports/robot/gains.yaml"), "--format", "c", "--node", "bal",
                           "--out", "c"], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    header = (tmp_path / "c" / "bal.h").read_text()
    assert "the job the set was tuned on" in header
    assert "#define bal_TUNED_DELAY 2" in header and "#define bal_TUNED_LAG 0.005" in header
    # The robot job draws its pitch bias within +-0.012 rad, the delay a sample either way, the lag +-30 %.
    assert "#define bal_TUNED_BIAS_ALPHA_DRIFT 0.012" in header and "#define bal_TUNED_DELAY_DRIFT 1" in header
    assert "#define bal_TUNED_LAG_DRIFT 0.3" in header


@pytest.mark.parametrize("args,problem", [
    (["--format", "xml"], "--format: expected ros2, json, cpp or c, got 'xml'"),
    (["--format", "c"], "--out: --format c writes two files: name their folder"),
    (["--format", "ros2", "--check"], "--check: only --format c is compiled and checked"),
    (["--format", "c", "--precision", "half", "--out", "x"], "--precision: expected double or float, got 'half'"),
    (["--format", "ros2", "--node", "my-node"], "--node: 'my-node' is not"),
    (["--format", "ros2", "--job", "no/such.yaml"], "no/such.yaml"),
])
def test_bad_export_arguments_exit_2(cli, tmp_path, args, problem):
    done = cli("export", GAINS, "--job", JOB, *args, check=False) if "--job" not in args else \
        cli("export", GAINS, *args, check=False)
    assert done.returncode == 2 and problem in done.stderr, done.stderr


def test_a_gain_file_without_a_job_needs_job(cli, tmp_path):
    bare = tmp_path / "bare.yaml"
    bare.write_text("gains: {kx: 1, kbeta: 1, c1: 1, c2: 1, c3: 1, c4: 1, c5: 1, k1: 1, k2: 1, k3: 1, k4: 1, gamma: 1, zeta: 1}\n")
    done = cli("export", bare, "--format", "cpp", check=False)
    assert done.returncode == 2 and f"{bare}: job: missing; pass --job JOB" in done.stderr
