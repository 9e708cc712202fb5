# No gain set in these bounds can catch the robot: each wheel gets at most 0.5 N m.
controller: {torque_limit: 0.5}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
scenarios:
  - {name: balance, duration: 3, initial: {alpha: 1.0}}
tuning:
  stages:
    - name: balancing
      free:
        c3: {lower: 0.5, upper: 20, scale: log}
        k2: {lower: 0.1, upper: 50, scale: log}
      cost: {scenarios: [balance], terms: {settle_alpha: 1}}
      optimizers: [{algorithm: GN_DIRECT_L, max_evals: 30}]
      starts: 2
