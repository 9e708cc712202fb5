# Identification of a robot from its log alone: the plant's known parameters
# and what to estimate. No scenarios and no gains: nothing is simulated.
#   build/twbmr identify configs/identify_from_log.yaml --out identified.yaml
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015,
        I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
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
