# The loop the exported C controller is checked in: the robot job's plant,
# noisy late sensors with a bias, a filter on the rates, a motor lag, and
# scenarios that balance, follow a line, follow a circle (whose heading rate
# beta_dot_d the kinematic law feeds forward) and turn through +-pi (where
# the heading error wraps). The tests vary the controller's options around it.
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 30, m_w: 2, J: 0.03, K: 0.015,
        I_A: 0.005, I_B: 0.0063, I_C: 0.002, g: 9.81, c: 0.9}
controller: {type: ftsmc, Ts: 0.001, boundary_layer: 0.15, torque_limit: 50, eps: 0.001,
             lowpass: {alpha_dot: 160, beta_dot: 120, v: 40}}
actuator: {time_constant: 0.004}
sensors:
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
  bias: {alpha: 0.005}
  delay: 2
  seed: 7
scenarios:
  - {name: balance, duration: 4, initial: {alpha: 0.5}, reference: {type: hold}}
  - {name: track, duration: 4, initial: {x: -1, y: -1, alpha: 0.2}, reference: {type: line, v: 1.0, heading: 0}}
  - {name: circle, duration: 4, initial: {x: -0.2, alpha: 0.1}, reference: {type: circle, v: 0.8, radius: 2}}
  - {name: turn, duration: 4, initial: {beta: 3.0}, reference: {type: hold, beta: -3.0}}
