# A small Monte-Carlo verification job: the identified robot of the
# identification example (scale 3), with its sensors, delay and friction range.
plant: {m_p: 30, c: 0.9, J: 0.03}
controller: {boundary_layer: 0.02}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
sensors:
  noise: {alpha: 0.002, alpha_dot: 0.01, v: 0.005, beta_dot: 0.01}
  delay: 2
scenarios:
  - name: balance
    duration: 6
    initial: {alpha: 0.5}
  - name: track
    duration: 6
    initial: {x: -1, y: -1, alpha: 0.2}
    reference: {type: line, v: 1.0}
uncertainty:
  samples: 40
  seed: 3
  identified: {file: identified_example.yaml, scale: 3}
  parameters:
    I_A: {uniform: {lower: 0.004, upper: 0.006}}
    I_C: {relative: {std: 0.2}}
robustness:
  scenarios: [balance, track]
  requirements:
    settle_all: {max: 5.9, probability: 0.95}
