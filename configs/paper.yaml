# The paper's robot, controller and scenarios (Section 4; SPEC §6).
# Every command reads this job: twbmr simulate / tune / report / check.
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015,
        I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
controller:
  type: ftsmc
  Ts: 0.001
  substeps: 1
  q1: 5
  p1: 7
  q2: 5
  p2: 7
  eps: 0.001
  boundary_layer: 0
  torque_limit: null
# Starting gain set: see README, "The starting gain set".
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
scenarios:
  - name: balance
    duration: 10
    initial: {alpha: 1.0}
    reference: {type: hold}
  - name: track
    duration: 10
    initial: {x: -1, y: -1, alpha: 1.0}
    reference: {type: line, v: 1.0, heading: 0}
  - name: robust_dist
    duration: 10
    initial: {x: -1, y: -1, alpha: 1.0}
    reference: {type: line, v: 1.0, heading: 0}
    disturbance: {channel: u1, amplitude: 1.0, frequency: 40}
  - name: robust_payload
    duration: 10
    initial: {x: -1, y: -1, alpha: 1.0}
    reference: {type: line, v: 1.0, heading: 0}
    disturbance: {channel: u1, amplitude: 1.0, frequency: 40}
    plant: {m_p: 33}
  - name: robust_dist_balance
    duration: 10
    initial: {alpha: 1.0}
    reference: {type: hold}
    disturbance: {channel: u1, amplitude: 1.0, frequency: 40}
  - name: robust_payload_balance
    duration: 10
    initial: {alpha: 1.0}
    reference: {type: hold}
    disturbance: {channel: u1, amplitude: 1.0, frequency: 40}
    plant: {m_p: 33}
  - name: compare
    duration: 10
    initial: {alpha: 1.0, beta: 0.5235987755982988}
    reference: {type: hold}
  - name: compare_dist
    duration: 10
    initial: {alpha: 1.0, beta: 0.5235987755982988}
    reference: {type: hold}
    disturbance: {channel: u1, amplitude: 0.5, frequency: 20}
  - name: compare_hsmc
    duration: 10
    initial: {alpha: 1.0, beta: 0.5235987755982988}
    reference: {type: hold}
    controller: {type: hsmc}
  - name: compare_dist_hsmc
    duration: 10
    initial: {alpha: 1.0, beta: 0.5235987755982988}
    reference: {type: hold}
    disturbance: {channel: u1, amplitude: 0.5, frequency: 20}
    controller: {type: hsmc}
