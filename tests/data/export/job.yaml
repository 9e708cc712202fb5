# A job whose controller options and plant differ from every default, for the
# export tests: each exported value must be this file's, bit for bit.
plant: {m_p: 31.25, c: 0.8999999999999999, J: 0.029950629771546593, I_B: 0.00628968288985471}
controller: {type: hsmc, Ts: 0.002, q1: 3, p1: 5, q2: 7, p2: 9, eps: 0.00025, boundary_layer: 0, torque_limit: 80.5}
scenarios:
  - {name: balance, duration: 1, initial: {alpha: 0.3}}
