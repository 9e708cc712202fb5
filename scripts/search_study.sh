#!/usr/bin/env bash
# The search benchmark of docs/search.md, into reports/search/: every
# strategy of bench/search.yaml that the shipped jobs' stages are compared
# with, on the paper job's balancing stage (its own problem and the two
# overshoot bounds of the fronts) and on the robot job's robust stage, three
# seeds each, with equal budgets. About ten minutes on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
search=(build/twbmr bench --search bench/search.yaml)
"${search[@]}" --problems paper_balancing,overshoot_0.40,overshoot_0.60 \
  --strategies screen_sbplx_raced,crs2_sbplx,screen_neldermead,ipop_cmaes,screen_sbplx_wide,screen_sbplx_linear \
  --out reports/search/paper
"${search[@]}" --problems robot_robust \
  --strategies sbplx_local,crs2_sbplx,screen_neldermead,ipop_cmaes,screen_sbplx_wide --out reports/search/robot
"${search[@]}" --problems robot_robust_full --strategies sbplx_local,screen_neldermead,crs2_sbplx \
  --out reports/search/robot_full
