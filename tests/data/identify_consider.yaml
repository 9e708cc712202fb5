# A 44 kg robot identified with I_A, I_C and K fixed at CAD values 16 %, 20 %
# and 12 % off the truth, given as consider parameters with stds that cover
# those errors (docs/identification.md, "Consider parameters"). The log is
# made by `twbmr log` from the scenario below, whose plant is the truth.
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 40, m_w: 2, J: 0.04, K: 0.0132,
        I_A: 0.0042, I_B: 1.0, I_C: 0.0024, g: 9.81, c: 1.5}
controller: {type: ftsmc, Ts: 0.001, boundary_layer: 0.1, torque_limit: 80}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
scenarios:
  - name: truth
    duration: 12
    initial: {alpha: 0.05}
    reference: {type: hold}
    plant: {m_p: 44, c: 1.7, J: 0.045, I_B: 1.3, I_A: 0.005, I_C: 0.002, K: 0.015}
    excitation:
      u1: {amplitude: 30, f_min: 0.2, f_max: 8, components: 12}
      u2: {amplitude: 4, f_min: 0.2, f_max: 8, components: 12}
    sensors:
      noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
      seed: 5
log:
  scenario: truth
  seed: 3
identify:
  log: consider_log.csv
  method: multiple_shooting
  free:
    m_p: {initial: 30, lower: 5, upper: 100}
    c:   {initial: 0.5, lower: 0, upper: 5}
    J:   {initial: 0.02, lower: 0, upper: 1}
    I_B: {initial: 0.5, lower: 0, upper: 5}
  consider:
    I_A: {std: 0.0012}
    I_C: {std: 0.0005}
    K:   {relative: {std: 0.2}}
  noise: {alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
