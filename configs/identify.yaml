# Identification example: the nominal plant is the paper's; the
# robot that made the log is heavier, with more bearing friction and heavier
# wheels (the `excited` scenario's plant). Make the log with
#   build/twbmr log configs/identify.yaml --out configs/logs/excited.csv
# and identify with
#   build/twbmr identify configs/identify.yaml --out identified.yaml --report reports/identify
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015,
        I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
controller: {type: ftsmc, Ts: 0.001}
# The starting gain set of configs/paper.yaml: gentle torques, stays up under
# the excitation on the heavier robot.
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
scenarios:
  - name: excited
    duration: 10
    initial: {alpha: 0.1}
    reference: {type: hold}
    plant: {m_p: 30, c: 0.9, J: 0.03}
    # Tens of N m of multisine on u1 (pitch and speed), a few on u2 (yaw).
    excitation:
      u1: {amplitude: 30, f_min: 0.2, f_max: 8, components: 12}
      u2: {amplitude: 3, f_min: 0.2, f_max: 8, components: 12}
log:
  scenario: excited
  seed: 1
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
identify:
  log: logs/excited.csv
  method: equation_error
  free:
    m_p: {initial: 20, lower: 5, upper: 80}
    c:   {initial: 0.3, lower: 0, upper: 5}
    J:   {initial: 0.01, lower: 0, upper: 1}
    I_B: {initial: 0.01, lower: 0, upper: 1}
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
  loss: {type: huber, scale: 2.0}
