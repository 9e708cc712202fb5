"""`import twbmr` against the command line and the records it keeps: a run is
the CLI's CSV bit for bit, a cost is the value regression.yaml records, bad
input raises with the CLI's message."""
import sys
import threading

import numpy as np
import pytest
import yaml

import twbmr
from conftest import read_csv_columns, same_bits


@pytest.mark.parametrize("job,gains,scenario", [
    ("configs/paper.yaml", None, "balance"),
    ("configs/paper.yaml", "reports/paper/gains.yaml", "robust_payload"),
    ("configs/paper.yaml", "reports/paper/gains.yaml", "compare_dist_hsmc"),
    # A set tuned with a boundary layer, on a scenario with sensors.
    ("configs/robot.yaml", "reports/robot/gains.yaml", "track"),
])
def test_simulate_equals_the_cli_csv_bit_for_bit(source, cli, tmp_path, job, gains, scenario):
    out = tmp_path / "run.csv"
    args = ["simulate", job, "--scenario", scenario, "--out", out] + (["--gains", gains] if gains else [])
    cli(*args)
    expected = read_csv_columns(out)
    gain_file = str(source / gains) if gains else ""
    r = twbmr.simulate(twbmr.load_job(str(source / job), gains=gain_file), gains=gain_file or None, scenario=scenario)
    assert r.columns == list(expected)
    for name, column in expected.items():
        assert same_bits(r[name], column), name
    assert len(r) == len(expected["t"])


def test_simulate_metrics_are_the_cli_s(source, cli):
    printed = cli("simulate", "configs/paper.yaml", "--scenario", "balance").stdout
    r = twbmr.simulate(twbmr.load_job(str(source / "configs/paper.yaml")), scenario="balance")
    assert r.outcome == "completed" and r.t_end == 10
    assert f"{r.metrics['settle_all']:.4g}" in printed  # the table prints 4 digits
    # Settling from 1 rad with the paper's gains: a known figure of the report.
    assert r.metrics["settle_all"] == pytest.approx(4.687)
    assert r["alpha"][0] == 1.0


def test_cost_equals_what_regression_yaml_records(source):
    path = source / "configs/regression.yaml"
    records = yaml.safe_load(path.read_text())["records"]
    assert len(records) >= 3
    for rec in records:
        job = twbmr.load_job(str(path.parent / rec["job"]))
        gains = str(path.parent / rec["gains"]) if "gains" in rec else job.gains
        now = twbmr.cost(job, rec["cost"], gains)
        recorded, tol = rec["recorded"]["cost"], rec["tolerance"]
        assert abs(now - recorded) <= tol["abs"] + tol["rel"] * abs(recorded), rec["name"]


def test_stage_cost_is_what_the_tuner_reported(source):
    # The robot job's single stage, on the identified plant it was tuned on.
    gains = yaml.safe_load((source / "reports/robot/gains.yaml").read_text())
    job = twbmr.load_job(str(source / "configs/robot.yaml"), identified=str(source / "configs/robot_identified.yaml"))
    stage = gains["stages"][-1]
    assert twbmr.cost(job, stage["name"], str(source / "reports/robot/gains.yaml")) == stage["cost"]


def test_a_stage_by_name_is_its_cost_mapping(source):
    job_file = source / "configs/paper.yaml"
    stages = yaml.safe_load(job_file.read_text())["tuning"]["stages"]
    job = twbmr.load_job(str(job_file))
    for stage in stages[:3]:
        assert twbmr.cost(job, stage["name"], job.gains) == twbmr.cost(job, stage["cost"], job.gains)


def test_gains_as_array_dict_or_gainset_cost_the_same(source):
    job = twbmr.load_job(str(source / "configs/paper.yaml"))
    g = job.gains
    as_array = twbmr.cost(job, "kinematic", g.array)
    assert as_array == twbmr.cost(job, "kinematic", g.to_dict()) == twbmr.cost(job, "kinematic", g)
    assert list(g.keys()) == list(twbmr.GAIN_NAMES) and len(twbmr.GAIN_NAMES) == 13


def test_a_gain_file_s_options_go_with_it(source):
    # The robot set was tuned with its own boundary layer and measurement
    # filter: a simulation with the file runs them, whatever the job says.
    job = twbmr.load_job(str(source / "configs/robot.yaml"))
    path = str(source / "reports/robot/gains.yaml")
    written = yaml.safe_load(open(path))["controller"]
    job_options = yaml.safe_load(open(source / "configs/robot.yaml"))["controller"]
    assert written["boundary_layer"] != job_options["boundary_layer"] and written["lowpass"] != job_options["lowpass"]
    assert twbmr.load_gains(path).boundary_layer == written["boundary_layer"]
    with_file = twbmr.simulate(job, gains=path, scenario="balance")
    gains_only = twbmr.simulate(job, gains=twbmr.load_gains(path).array, scenario="balance")
    layer_only = twbmr.simulate(job, gains=twbmr.GainSet(twbmr.load_gains(path).to_dict(),
                                                         boundary_layer=written["boundary_layer"]), scenario="balance")
    again = twbmr.simulate(job, gains=twbmr.GainSet(path, boundary_layer=written["boundary_layer"]), scenario="balance")
    # The gains alone run with the job's options, another controller; so do the
    # gains with the set's layer but the job's filter.
    assert not same_bits(with_file["u1"], gains_only["u1"])
    assert not same_bits(with_file["u1"], layer_only["u1"])
    assert same_bits(with_file["u1"], again["u1"])


def test_saved_gains_read_back_bit_for_bit(source, cli, tmp_path):
    values = np.array([1e-05, 0.1, 1 / 3, 5e-324, 2.2250738585072014e-308, 1e300, 123456789.12345679, 0.0, 7.0,
                       np.nextafter(1.0, 2.0), 3.3, 14.6, 0.14])
    path = tmp_path / "saved.yaml"
    twbmr.save_gains(str(path), twbmr.GainSet(values, boundary_layer=0.05))
    back = twbmr.load_gains(str(path))
    assert same_bits(back.array, values) and back.boundary_layer == 0.05 and back.eps is None
    by_pyyaml = yaml.safe_load(path.read_text())["gains"]
    assert all(isinstance(v, float) for v in by_pyyaml.values())
    assert same_bits([by_pyyaml[n] for n in twbmr.GAIN_NAMES], values)
    # The CLI takes the file as a gain set.
    cli("simulate", "configs/paper.yaml", "--gains", path, "--scenario", "balance")


def test_identify_gives_the_cli_s_estimates(source, cli, tmp_path):
    out = tmp_path / "identified.yaml"
    cli("identify", "configs/identify_from_log.yaml", "--out", out)
    by_cli = yaml.safe_load(out.read_text())
    r = twbmr.identify(twbmr.load_job(str(source / "configs/identify_from_log.yaml")))
    assert r["names"] == list(by_cli["parameters"])
    assert same_bits(r["values"], [by_cli["parameters"][n]["value"] for n in r["names"]])
    assert same_bits(r["stds"], [by_cli["parameters"][n]["std"] for n in r["names"]])
    cov = r["covariance"]
    assert np.allclose(np.diag(cov), r["stds"] ** 2, rtol=1e-12, atol=0)
    assert np.allclose(cov, cov.T, rtol=1e-12, atol=0)
    assert np.all(np.linalg.eigvalsh(cov) > 0)
    # The robot behind the log has m_p = 30 kg, c = 0.9 (configs/identify.yaml).
    assert r["plant"]["m_p"] == pytest.approx(30, rel=0.005)


BAD_JOB = """plant: {m_p: 27}
controller:
  Ts: 0.001
  boundary_layr: 0.1
scenarios:
  - {name: balance, duration: 1, initial: {alpha: 1.0}}
"""


def test_a_bad_job_raises_the_cli_s_message(cli, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_JOB)
    done = cli("simulate", path, check=False)
    assert done.returncode == 2
    with pytest.raises(twbmr.InputError) as e:
        twbmr.load_job(str(path))
    assert isinstance(e.value, ValueError)
    assert f"{path}:4:" in str(e.value) and "controller.boundary_layr" in str(e.value)
    assert done.stderr.strip() == f"twbmr: error: {e.value}"


@pytest.mark.parametrize("gains,problem", [
    ({"kx": 1.0}, "missing kbeta"),
    ([1.0] * 12, "expected 13 numbers"),
    ([1.0] * 12 + [-1.0], "gains.zeta: must be a finite number >= 0"),
    ([1.0] * 12 + [float("nan")], "gains.zeta: must be a finite number >= 0"),
])
def test_bad_gains_raise(source, gains, problem):
    job = twbmr.load_job(str(source / "configs/paper.yaml"))
    with pytest.raises(twbmr.InputError, match=problem):
        twbmr.simulate(job, gains=gains)


def test_bad_names_raise(source):
    job = twbmr.load_job(str(source / "configs/paper.yaml"))
    with pytest.raises(twbmr.InputError, match="no scenario named 'balanse'.*balance"):
        twbmr.simulate(job, scenario="balanse")
    with pytest.raises(twbmr.InputError, match="no tuning stage named 'inner'.*balancing"):
        twbmr.cost(job, "inner", job.gains)
    with pytest.raises(twbmr.InputError, match="terms.setle_all"):
        twbmr.cost(job, {"scenarios": ["balance"], "terms": {"setle_all": 1}}, job.gains)
    with pytest.raises(twbmr.InputError, match="gains.yaml"):
        twbmr.load_gains(str(source / "no/such/gains.yaml"))


def test_the_gil_is_released_while_simulating(source):
    job = twbmr.load_job(str(source / "configs/paper.yaml"))
    inside, done = threading.Event(), threading.Event()

    def worker():
        inside.set()
        # Long enough (about 50 ms) for this thread to be scheduled on a busy
        # machine; between the calls the worker holds the GIL.
        for _ in range(20):
            twbmr.simulate(job, scenario="balance")
        done.set()

    # With a switch interval of minutes, a thread that holds the GIL keeps it
    # until it blocks or releases it: this thread can run while the worker
    # simulates only if simulate() releases the GIL.
    interval = sys.getswitchinterval()
    sys.setswitchinterval(300)
    counted = 0
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        inside.wait()
        while not done.wait(0.0005):
            counted += 1
        thread.join()
    finally:
        sys.setswitchinterval(interval)
    assert counted >= 2
