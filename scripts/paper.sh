#!/usr/bin/env bash
# The main job of the README: the identification example, the trade-offs the
# paper's claims sit on (a Pareto front of settling time against the overshoot
# bound, the torque-limit search, and the linear designs from growing initial
# tilts that explain the overshoot limit), then the tuning of the paper's
# controller, whose report (reports/paper/report.md) shows all of them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/twbmr identify configs/identify.yaml --out reports/paper/identify/identified.yaml --report reports/paper/identify
build/twbmr sweep configs/paper.yaml --stage balancing --requirement overshoot_alpha \
  --values 0.3,0.35,0.4,0.45,0.5,0.55,0.6,0.8,1,1.2 --budget 1 --quiet --out reports/paper/pareto
build/twbmr sweep configs/paper.yaml --stage balancing --torque-limits 10,20,30,50,100,200 \
  --settle 2.95 --budget 0.5 --quiet --out reports/paper/torque_limit
build/twbmr poles configs/paper.yaml --tilts 0.01,0.25,0.5,0.75,1 --step 0.5 --out reports/paper/poles
build/twbmr tune configs/paper.yaml --out reports/paper "$@"
