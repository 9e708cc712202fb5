#!/usr/bin/env bash
# The main job of the README: the identification example, the trade-offs the
# paper's claims sit on (a Pareto front of settling time against the overshoot
# bound, the same front under per-wheel torque limits, the torque-limit
# search, and the linear designs from growing initial tilts that explain the
# overshoot limit), then the tuning of the paper's
# controller, whose report (reports/paper/report.md) shows all of them, and the
# robot job (reports/robot/), whose Monte-Carlo the paper report compares.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/twbmr identify configs/identify.yaml --out reports/paper/identify/identified.yaml --report reports/paper/identify
# The fronts are searched with screen_sbplx_linear, which won the bounded
# problems (overshoot 0.40 and 0.60 rad) of `twbmr bench --search
# bench/search.yaml` (reports/search/linear/); the tuning below keeps the
# stage's own CRS2 + subplex, which won the stage's own problem.
front=(--stage balancing --requirement overshoot_alpha --strategy screen_sbplx_linear)
build/twbmr sweep configs/paper.yaml "${front[@]}" \
  --values 0.3,0.35,0.4,0.45,0.5,0.55,0.6,0.8,1,1.2 --budget 1 --quiet --out reports/paper/pareto
# The same front re-tuned under per-wheel torque limits a motor can deliver.
for limit in 50 100 200; do
  build/twbmr sweep configs/paper.yaml "${front[@]}" --values 0.4,0.6,1 \
    --torque-limit "$limit" --budget 1 --quiet --out "reports/paper/pareto_torque_$limit"
done
build/twbmr sweep configs/paper.yaml --stage balancing --torque-limits 10,20,30,50,100,200 \
  --settle 2.95 --budget 0.5 --quiet --out reports/paper/torque_limit
build/twbmr poles configs/paper.yaml --tilts 0.01,0.25,0.5,0.75,1 --step 0.5 --out reports/paper/poles
build/twbmr tune configs/paper.yaml --out reports/paper --no-report "$@"
# The robot of the identification example: its plant identified from its log,
# tuned with its sensors, delay, bias, torque limit, motor lag and uncertainty,
# then the sets verified on 1000 fresh plants of it (the paper's, the robot's
# set tuned for an ideal actuator, and the new one); the paper report compares them.
build/twbmr identify configs/identify.yaml --out configs/robot_identified.yaml >/dev/null
build/twbmr tune configs/robot.yaml --identified configs/robot_identified.yaml --out reports/robot "$@"
robot=(configs/robot.yaml --identified configs/robot_identified.yaml --samples 1000 --quiet)
build/twbmr robustness "${robot[@]}" --gains reports/robot/gains.yaml --out reports/robot/robustness
build/twbmr robustness "${robot[@]}" --gains reports/robot/gains.yaml --out reports/paper/on_robot/robot_set >/dev/null
build/twbmr robustness "${robot[@]}" --gains reports/paper/gains.yaml --out reports/paper/on_robot/paper_set >/dev/null
build/twbmr robustness "${robot[@]}" --gains configs/sets/robot_ideal_actuator.yaml \
  --out reports/paper/on_robot/ideal_actuator_set >/dev/null
build/twbmr report configs/paper.yaml --gains reports/paper/gains.yaml --history reports/paper/history.csv --out reports/paper
