#!/usr/bin/env python3
"""What a notebook does with twbmr: load the paper's job, scan one gain of the
balancing loop, polish the kinematic gains with scipy, and plot the result.

    PYTHONPATH=build/python python3 examples/python/tune_a_stage.py [--out DIR]

Runs headless (matplotlib's Agg backend) and writes DIR/scan.png,
DIR/tuned.png and DIR/gains.yaml.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np
import scipy.optimize

import twbmr

ROOT = pathlib.Path(__file__).resolve().parents[2]


def scan_gain(job, stage, name, values):
    """The stage's cost as one gain moves, the others held at the job's."""
    costs = []
    for value in values:
        g = job.gains.to_dict()
        g[name] = value
        costs.append(twbmr.cost(job, stage, g))
    return np.array(costs)


def polish(job, stage, names, max_evals):
    """Nelder-Mead on the log of the named gains, from the job's values."""
    start = job.gains.to_dict()

    def gains_at(log_values):
        g = dict(start)
        g.update(zip(names, np.exp(log_values)))
        return g

    result = scipy.optimize.minimize(lambda z: twbmr.cost(job, stage, gains_at(z)),
                                     np.log([start[n] for n in names]), method="Nelder-Mead",
                                     options={"maxfev": max_evals, "xatol": 1e-3, "fatol": 1e-4})
    return gains_at(result.x), result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("python_example"))
    parser.add_argument("--evals", type=int, default=80, help="Nelder-Mead's evaluation budget")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    job = twbmr.load_job(str(ROOT / "configs/paper.yaml"))
    print(f"{job}: scenarios {', '.join(job.scenarios)}; stages {', '.join(job.stages)}")

    # 1. Scan the proportional reaching gain k2 of the balancing loop.
    k2 = np.logspace(-1, 1.5, 26)
    costs = scan_gain(job, "balancing", "k2", k2)
    best = k2[np.argmin(costs)]
    print(f"balancing cost over k2 in [{k2[0]:.3g}, {k2[-1]:.3g}]: lowest {costs.min():.4g} at k2 = {best:.3g}")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(k2, costs, "o-", ms=3)
    ax.set(xlabel="k2 (1/s)", ylabel="balancing stage cost", yscale="log", title="Scan of k2, other gains the paper's")
    fig.tight_layout()
    fig.savefig(args.out / "scan.png", dpi=120)

    # 2. Polish the kinematic gains kx, kbeta on the kinematic stage's cost.
    before = twbmr.cost(job, "kinematic", job.gains)
    tuned, result = polish(job, "kinematic", ["kx", "kbeta"], args.evals)
    print(f"kinematic cost {before:.4g} -> {result.fun:.4g} in {result.nfev} evaluations: "
          f"kx = {tuned['kx']:.4g}, kbeta = {tuned['kbeta']:.4g}")
    twbmr.save_gains(str(args.out / "gains.yaml"), tuned)

    # 3. The line tracking run before and after.
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for label, gains in [("paper's gains", job.gains), ("kx, kbeta polished", tuned)]:
        r = twbmr.simulate(job, gains=gains, scenario="track")
        ax1.plot(r["t"], r["alpha"], lw=1, label=f"{label}: settles {r.metrics['settle_all']:.2f} s")
        ax2.plot(r["x"], r["y"], lw=1, label=label)
    r = twbmr.simulate(job, gains=tuned, scenario="track")
    ax2.plot(r["x_d"], r["y_d"], "k--", lw=0.8, label="reference")
    ax1.set(xlabel="t (s)", ylabel="alpha (rad)", title="Tilt while tracking the line")
    ax2.set(xlabel="x (m)", ylabel="y (m)", title="Path from (-1, -1)")
    ax1.legend(fontsize=8)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out / "tuned.png", dpi=120)
    print(f"wrote {args.out / 'scan.png'}, {args.out / 'tuned.png'} and {args.out / 'gains.yaml'}")


if __name__ == "__main__":
    main()
