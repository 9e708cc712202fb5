# A robot whose motors run on a plain duty (docs/model.md §13): its exported
# controller has NAME_duty, which --check holds against the duty of the
# filtered readings.
controller: {boundary_layer: 0.05, torque_limit: 100, lowpass: {v: 30, alpha_dot: 40}}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
actuator:
  motor: {stall_torque: 90, no_load_speed: 30, drive: voltage}
  friction: {coulomb: 0.5}
sensors: {noise: {alpha: 0.002, alpha_dot: 0.01, v: 0.005, beta_dot: 0.01}, delay: 1, seed: 3}
scenarios:
  - {name: balance, duration: 3, initial: {alpha: 0.3}, reference: {type: hold}}
  - {name: circle, duration: 3, initial: {x: -0.2, alpha: 0.1}, reference: {type: circle, v: 0.8, radius: 2}}
