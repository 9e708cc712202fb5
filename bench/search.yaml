# Search strategies compared by `twbmr bench --search bench/search.yaml`:
# each strategy searches each problem's stage (same cost, same box) with the
# problem's budget, once per seed. A strategy's `screen` is the fraction of
# the budget spent on its quasi-random design; the rest is split evenly over
# its starts, and each start's share over its optimizers.
seeds: [1, 2, 3]
problems:
  - {name: overshoot_0.40, job: ../configs/paper.yaml, stage: balancing, bound: {overshoot_alpha: 0.40}, budget: 26400}
  - {name: overshoot_0.60, job: ../configs/paper.yaml, stage: balancing, bound: {overshoot_alpha: 0.60}, budget: 26400}
  - {name: robot_robust, job: ../configs/robot.yaml, identified: ../configs/robot_identified.yaml, stage: robust,
     budget: 3600}
strategies:
  # What the paper job shipped with before: CRS2 then a subplex polish, 8 starts.
  - name: crs2_sbplx
    starts: 8
    optimizers: [{algorithm: GN_CRS2_LM, share: 0.758}, {algorithm: LN_SBPLX, share: 0.242}]
  # The plain baseline: random (here quasi-random) screening, Nelder-Mead from the best 12.
  - name: screen_neldermead
    screen: 0.1515
    starts: 12
    optimizers: [{algorithm: LN_NELDERMEAD}]
  # IPOP-CMA-ES from 8 starts (the job's gains and 7 random points).
  - name: ipop_cmaes
    starts: 8
    optimizers: [{algorithm: cmaes, sigma: 0.3}]
  # CMA-ES from the best 8 screened points.
  - name: screen_cmaes
    screen: 0.1515
    starts: 8
    optimizers: [{algorithm: cmaes, sigma: 0.1}]
  # Subplex from the best 12 screened points.
  - name: screen_sbplx
    screen: 0.1515
    starts: 12
    optimizers: [{algorithm: LN_SBPLX}]
