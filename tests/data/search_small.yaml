# A small search benchmark for the tests: the small tuning job, two strategies.
seeds: [1, 2]
problems:
  - {name: small, job: tune_small.yaml, stage: balancing, budget: 300}
  - {name: small_bound, job: tune_small.yaml, stage: balancing, bound: {overshoot_alpha: 0.5}, budget: 300}
strategies:
  - {name: crs2_sbplx, starts: 3, optimizers: [{algorithm: GN_CRS2_LM, share: 0.6}, {algorithm: LN_SBPLX, share: 0.4}]}
  - {name: screen_cmaes, screen: 0.2, starts: 3, optimizers: [{algorithm: cmaes, sigma: 0.1}]}
