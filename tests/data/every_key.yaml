# Every key of the job reference (docs/jobs.md) at least once: the job
# reference's test reads it and checks that the readers look for every key
# of the table and for no other.
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015, I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
controller: {type: ftsmc, Ts: 0.001, substeps: 1, q1: 5, p1: 7, q2: 5, p2: 7, eps: 0.001, boundary_layer: 0, torque_limit: null,
             lowpass: {x: 100, y: 100, beta: 100, alpha: 100, v: 100, alpha_dot: 100, beta_dot: 100}}
actuator: {time_constant: 0.002, motor: {stall_torque: 60, no_load_speed: 25, drive: current}, friction: {coulomb: 0.5, smoothing: 0.05}}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
sensors:
  noise: {x: 0, y: 0, beta: 0, alpha: 0.001, v: 0, alpha_dot: 0.01, beta_dot: 0}
  bias: {x: 0, y: 0, beta: 0, alpha: 0.002, v: 0, alpha_dot: 0, beta_dot: 0}
  delay: 1
  seed: 7
  encoder: {counts_per_rev: 2048}
scenarios:
  - name: balance
    duration: 2
    initial: {x: 0, y: 0, beta: 0, alpha: 1.0, v: 0, alpha_dot: 0, beta_dot: 0}
    reference: {type: hold, x: 0, y: 0, beta: 0}
    disturbance: {channel: u1, amplitude: 1, frequency: 40, phase: 0}
  - name: track
    duration: 2
    initial: {x: -1, y: -1, alpha: 1.0}
    reference: {type: line, v: 1, heading: 0, x0: 0, y0: 0}
    controller: {type: hsmc, torque_limit: 200}
    plant: {m_p: 33}
    sensors: {noise: {alpha: 0.001}, bias: {v: 0.01}, delay: 0, seed: 3}
    actuator: {time_constant: 0.001}
  - name: turn
    duration: 2
    reference: {type: circle, v: 0.5, heading: 0, x0: 0, y0: 0, radius: 2}
    excitation:
      u1: {amplitude: 1, f_min: 0.2, f_max: 5, components: 10}
      u2: {amplitude: 0.5, f_min: 0.2, f_max: 5, components: 4}
uncertainty:
  samples: 8
  seed: 1
  identified: {file: identified_example.yaml, scale: 1}
  parameters:
    I_C: {normal: {mean: 0.002, std: 0.0001}}
    m_w: {uniform: {lower: 1.9, upper: 2.1}}
    K: {relative: {std: 0.1}}
  drift:
    sensors.bias.alpha: {uniform: {lower: -0.01, upper: 0.01}}
    sensors.bias.v: {normal: {mean: 0, std: 0.001}}
    sensors.delay: {offsets: [0, 1], probabilities: [0.5, 0.5]}
    actuator.time_constant: {relative: {std: 0.2}}
    actuator.motor.stall_torque: {relative: {std: 0.05}}
    actuator.motor.no_load_speed: {relative: {std: 0.05}}
    actuator.friction.coulomb: {uniform: {lower: 0.2, upper: 1.0}}
tuning:
  seed: 3
  stages:
    - name: balancing
      free:
        c3: {lower: 0.5, upper: 20, scale: log}
        eps: {lower: 0.0001, upper: 0.01}
      hold: {c1: 0, c2: 0}
      cost:
        scenarios: [balance, track]
        weights: [1, 0.5]
        terms: {settle_alpha: 1, itae_alpha: 1}
        requirements: {overshoot_alpha: {max: 0.4, weight: 100, probability: 0.9, hard: true}}
        combine: sum
        failure_penalty: 100000
        bands: {position: 0.05, speed: 0.05, angle: 0.02}
        samples: 4
        aggregate: cvar
        cvar_alpha: 0.5
      optimizers:
        - {algorithm: cmaes, max_evals: 20, max_time: 0, xtol_rel: 1e-6, population: 6, sigma: 0.2}
        - {algorithm: LN_SBPLX, max_evals: 20, initial_step: 0.05}
      starts: 2
      start_spread: 0.5
      fork_spread: 0.05
      screen: 4
robustness:
  scenarios: [balance]
  requirements: {settle_all: {max: 5, probability: 0.9}}
identify:
  log: robot_log.csv
  method: multiple_shooting
  free:
    c: {initial: 0.7, lower: 0.1, upper: 2}
  consider:
    I_A: {std: 0.001}
    K: {relative: {std: 0.2}}
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
  loss: {type: huber, scale: 2}
  window: 101
  order: 3
  segment: 0.2
  max_iterations: 50
log:
  scenario: turn
  seed: 2
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
  outliers: {fraction: 0.01, size: 20}
