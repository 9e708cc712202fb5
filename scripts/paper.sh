#!/usr/bin/env bash
# The full reproduction: the trade-offs the paper's claims sit on (a Pareto
# front of settling time against the overshoot bound, the same front under
# per-wheel torque limits, the torque-limit search, and the linear designs
# from growing initial tilts that explain the overshoot limit), then the main
# job (scripts/main.sh: the identification example, the paper's and the
# robot's tunings and reports), whose paper report shows all of them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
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
# The robot's log as a robot writes it, and what identification finds in it.
build/twbmr log configs/identify.yaml --out configs/logs/excited.csv
build/twbmr log configs/identify_robot_log.yaml --columns-of configs/identify_robot_log.yaml --out configs/logs/robot.csv
build/twbmr identify configs/identify_robot_log.yaml --out configs/robot_log_identified.yaml --quiet
bash scripts/main.sh "$@"
