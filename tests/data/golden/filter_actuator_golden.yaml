# Public reference case for the measurement filter and the actuator lag (docs/model.md): filtered measurements and a lagging actuator.
# twbmr simulate with this job must reproduce filter_actuator_golden.csv to round-off (relative 1e-9).
controller: {boundary_layer: 0.05, torque_limit: 60, substeps: 2, lowpass: {alpha_dot: 30, beta_dot: 20, v: 50}}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
actuator: {time_constant: 0.004}
scenarios:
  - name: filtered_lagging_balance
    duration: 3
    initial: {alpha: 0.5, beta: 0.1}
    reference: {type: hold}
    sensors:
      noise: {alpha: 0.002, alpha_dot: 0.01, v: 0.005, beta_dot: 0.01}
      bias: {alpha: 0.005}
      delay: 2
      seed: 7
