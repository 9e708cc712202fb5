#!/usr/bin/env bash
# The full reproduction: the trade-offs the paper's claims sit on (a Pareto
# front of settling time against the overshoot bound, the same front under
# per-wheel torque limits, the torque-limit search, and the linear designs
# from growing initial tilts that explain the overshoot limit), the shipped
# logs and the worked example's identification, then the main job
# (scripts/main.sh: the identification example, the paper's and the robot's
# tunings and reports), whose paper report shows all of them.
#
# TWBMR_CHECK_OUT=DIR runs every step with a fiftieth of the budgets and a
# coarse pole grid, writes into DIR instead of reports/ and configs/, and
# leaves out the main job (CI runs it on its own): a check that the long
# script still runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out="${TWBMR_CHECK_OUT:-}"
reports="${out:-reports/paper}"
logs="${out:-configs/logs}"
budget() { if [ -n "$out" ]; then awk "BEGIN { print $1 / 50 }"; else echo "$1"; fi; }
pole_step=0.5
[ -n "$out" ] && pole_step=2
# The fronts are searched with screen_sbplx_linear, which reaches the lowest
# cost on the bounded problems (overshoot 0.40 and 0.60 rad) of
# `bash scripts/search_study.sh` (reports/search/paper/); the tuning keeps
# the stage's own raced search, which leads on the stage's own problem.
front=(--stage balancing --requirement overshoot_alpha --strategy screen_sbplx_linear)
build/twbmr sweep configs/paper.yaml "${front[@]}" \
  --values 0.3,0.35,0.4,0.45,0.5,0.55,0.6,0.8,1,1.2 --budget "$(budget 1)" --quiet --out "$reports/pareto"
# The same front re-tuned under per-wheel torque limits a motor can deliver.
for limit in 50 100 200; do
  build/twbmr sweep configs/paper.yaml "${front[@]}" --values 0.4,0.6,1 \
    --torque-limit "$limit" --budget "$(budget 1)" --quiet --out "$reports/pareto_torque_$limit"
done
build/twbmr sweep configs/paper.yaml --stage balancing --torque-limits 10,20,30,50,100,200 \
  --settle 2.95 --budget "$(budget 0.5)" --quiet --out "$reports/torque_limit"
build/twbmr poles configs/paper.yaml --tilts 0.01,0.25,0.5,0.75,1 --step "$pole_step" --out "$reports/poles"
# FTSMC against HSMC: each tuned through the paper job's stages from the same
# 8 seeds (the paper report's comparison claims read reports/paper/compare/).
if [ -z "$out" ]; then
  build/twbmr compare configs/paper.yaml --controllers ftsmc,hsmc --seeds 8 --quiet --out "$reports/compare"
fi
# The shipped logs, and what identification finds in the robot's.
build/twbmr log configs/identify.yaml --out "$logs/excited.csv"
build/twbmr log configs/identify_robot_log.yaml --columns-of configs/identify_robot_log.yaml --out "$logs/robot.csv"
build/twbmr log configs/identify_motor.yaml --out "$logs/motor.csv"
if [ -z "$out" ]; then
  build/twbmr identify configs/identify_robot_log.yaml --out configs/robot_log_identified.yaml --quiet
  bash scripts/main.sh "$@"
fi
