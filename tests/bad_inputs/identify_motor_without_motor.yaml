plant: {m_p: 27, c: 0.7}
controller: {type: ftsmc, Ts: 0.001}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
scenarios:
  - name: balance
    duration: 1
    initial: {alpha: 1.0}
    reference: {type: hold}
identify:
  log: log_nan.csv
  method: multiple_shooting
  free:
    actuator.motor.no_load_speed: {lower: 1, upper: 200}
