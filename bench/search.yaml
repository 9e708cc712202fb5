# Search strategies compared by `twbmr bench --search bench/search.yaml`:
# each strategy searches each problem's stage (same cost) with the problem's
# budget, once per seed. A strategy's `screen` is the fraction of the budget
# spent on its quasi-random design; the rest is split evenly over its starts,
# and each start's share over its optimizers. A strategy's `free:` replaces
# or adds to the stage's bounds (its own box). A strategy races its starts
# by successive halving (docs/search.md) only with `halving: true`.
seeds: [1, 2, 3]
problems:
  # The paper job's balancing stage as `twbmr tune` runs it (settling hard, overshoot soft).
  - {name: paper_balancing, job: ../configs/paper.yaml, stage: balancing}
  # The same stage with the overshoot bound hard, as `twbmr sweep` poses each point of the front.
  - {name: overshoot_0.40, job: ../configs/paper.yaml, stage: balancing, bound: {overshoot_alpha: 0.40}}
  - {name: overshoot_0.60, job: ../configs/paper.yaml, stage: balancing, bound: {overshoot_alpha: 0.60}}
  # A quarter of the robot stage's own budget (7500): each evaluation is
  # 24 runs (3 scenarios x 8 plants).
  - {name: robot_robust, job: ../configs/robot.yaml, identified: ../configs/robot_identified.yaml, stage: robust,
     budget: 1800}
  # The same at the stage's own budget (7500).
  - {name: robot_robust_full, job: ../configs/robot.yaml, identified: ../configs/robot_identified.yaml, stage: robust}
# What `twbmr sweep` searches a stage of a bounded problem above with when
# no --strategy is given: the strategy that reaches the lowest cost on those
# problems (reports/search/paper/).
sweep_strategy: screen_sbplx_linear
strategies:
  # The paper job's own search (configs/paper.yaml's stages): a screening
  # design of 12000 of the balancing stage's 18400 evaluations, then 16
  # subplex starts raced by successive halving with forks.
  - name: screen_sbplx_raced
    screen: 0.6522
    starts: 16
    halving: true
    fork_spread: 0.02
    optimizers: [{algorithm: LN_SBPLX}]
  # The robot job's own search (configs/robot.yaml's robust stage): subplex
  # with a short first step from the job's set and two more starts.
  - name: sbplx_local
    starts: 3
    optimizers: [{algorithm: LN_SBPLX, initial_step: 0.05}]
  # Global then local: CRS2 then a subplex polish, from 8 starts.
  - name: crs2_sbplx
    starts: 8
    optimizers: [{algorithm: GN_CRS2_LM, share: 0.758}, {algorithm: LN_SBPLX, share: 0.242}]
  # The plain baseline: (quasi-)random screening, Nelder-Mead from the best 12.
  - name: screen_neldermead
    screen: 0.1515
    starts: 12
    optimizers: [{algorithm: LN_NELDERMEAD}]
  # IPOP-CMA-ES from 8 starts (the job's gains and 7 random points).
  - name: ipop_cmaes
    starts: 8
    optimizers: [{algorithm: cmaes, sigma: 0.3}]
  # Screening and subplex from the best 12, in a wider box with kx free:
  # on the sliding manifold kx, gamma/zeta and c3 place the balancing poles,
  # and the fastest bounded sets lie near the stage's lower bounds of c1, c2,
  # c4, k1 and upper bound of k2.
  - name: screen_sbplx_wide
    screen: 0.1515
    starts: 12
    optimizers: [{algorithm: LN_SBPLX}]
    free:
      kx: {lower: 0.01, upper: 10, scale: log}
      c1: {lower: 1.0e-07, upper: 5, scale: log}
      c2: {lower: 1.0e-07, upper: 5, scale: log}
      c4: {lower: 1.0e-05, upper: 20, scale: log}
      k1: {lower: 1.0e-05, upper: 300, scale: log}
      k2: {lower: 0.01, upper: 5000, scale: log}
  # The balancing loop as a linear sliding surface: the terminal terms held
  # at 0, its poles placed by kx, gamma/zeta and c3, the reaching law by k1
  # and k2, in wide bounds; many short subplex runs from the best points of
  # a large screening design. The wide searches above drove c1, c2 and c4
  # to their lower bounds at the overshoot bounds, and searching them costs
  # screening points that the six others need.
  - name: screen_sbplx_linear
    screen: 0.303
    starts: 24
    optimizers: [{algorithm: LN_SBPLX}]
    hold: {c1: 0, c2: 0, c4: 0}
    free:
      kx: {lower: 0.1, upper: 5, scale: log}
      c3: {lower: 0.5, upper: 50, scale: log}
      k1: {lower: 1.0e-04, upper: 100, scale: log}
      k2: {lower: 0.01, upper: 5000, scale: log}
      gamma: {lower: 0.01, upper: 5, scale: log}
      zeta: {lower: 0.01, upper: 5, scale: log}
