# A small tuning job for the tests: the balancing loop only, short runs.
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
scenarios:
  - name: balance
    duration: 4
    initial: {alpha: 1.0}
    reference: {type: hold}
tuning:
  seed: 3
  stages:
    - name: balancing
      free:
        c3: {lower: 0.5, upper: 20, scale: log}
        c4: {lower: 0.001, upper: 5, scale: log}
        k2: {lower: 0.1, upper: 50, scale: log}
        zeta: {lower: 0.01, upper: 1, scale: log}
      cost:
        scenarios: [balance]
        terms: {settle_alpha: 1, itae_alpha: 1, overshoot_alpha: 1}
      optimizers:
        - {algorithm: GN_CRS2_LM, max_evals: 60}
        - {algorithm: LN_SBPLX, max_evals: 40}
      starts: 4
