# The paper's robot, controller and scenarios (Section 4; docs/model.md §6).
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
# The paper's hierarchy (Section 3.3): the balancing loop first, then the
# heading loop, then the kinematic gains, then a joint polish of all 13 on the
# robust multi-scenario cost. Settling by 3 s (2.95, a margin) is a hard
# requirement and the 0.4 rad overshoot a soft one: no set found meets both
# (README, "What the tuned paper set reaches"), and of the two the settling
# time is the one the paper's other claims (tracking, robustness) rest on.
tuning:
  seed: 1
  stages:
    - name: balancing
      free:
        c1: {lower: 0.00001, upper: 5, scale: log}
        c2: {lower: 0.00001, upper: 5, scale: log}
        c3: {lower: 0.1, upper: 50, scale: log}
        c4: {lower: 0.001, upper: 20, scale: log}
        k1: {lower: 0.001, upper: 300, scale: log}
        k2: {lower: 0.01, upper: 500, scale: log}
        gamma: {lower: 0.001, upper: 2, scale: log}
        zeta: {lower: 0.001, upper: 2, scale: log}
      cost:
        scenarios: [balance]
        terms: {settle_all: 1, settle_alpha: 0.5, overshoot_alpha: 2, itae_alpha: 0.5, itae_e_x: 0.2}
        requirements:
          settle_all: {max: 2.95, weight: 1000}
          overshoot_alpha: {max: 0.4, weight: 20}
      # A Halton screening of 12000 points (cheap: run as lanes; the same
      # design for every seed), then subplex from the best 16, raced by
      # successive halving with forks: every round keeps 16 searchers, the
      # survivors' forks drawn close around their best (docs/search.md). 16
      # points a step fill two cores of 8 lanes, where one start alone would
      # leave 15 of them idle. 400 evaluations a start end the stage in the
      # same basin for every seed; the polish gets what 800 would have cost.
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 400}
      screen: 12000
      starts: 16
      fork_spread: 0.02
    - name: heading
      free:
        c5: {lower: 0.1, upper: 20, scale: log}
        k3: {lower: 0.001, upper: 20, scale: log}
        k4: {lower: 0.01, upper: 50, scale: log}
      cost:
        scenarios: [compare]
        terms: {settle_e_beta: 1, itae_e_beta: 1, settle_all: 0.5}
      # Screened and raced with forks like the others: three gains need few
      # points, and 16 searchers fill both cores' lanes, where two DIRECT
      # starts asked for one point each at a time (docs/search.md).
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 40}
      screen: 128
      starts: 16
      fork_spread: 0.02
    - name: kinematic
      free:
        kx: {lower: 0.01, upper: 10, scale: log}
        kbeta: {lower: 0.01, upper: 10, scale: log}
      cost:
        scenarios: [track]
        terms: {settle_all: 1, itae_e_x: 0.5, itae_e_y: 0.5, overshoot_alpha: 1}
        requirements:
          settle_all: {max: 3.0, weight: 20}
      # Screened and raced with forks like the balancing stage: the set it
      # hands the polish decides which basin the polish ends in.
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 150}
      screen: 500
      starts: 16
      fork_spread: 0.02
    - name: robust_polish
      free:
        kx: {lower: 0.01, upper: 10, scale: log}
        kbeta: {lower: 0.01, upper: 10, scale: log}
        c1: {lower: 0.00001, upper: 5, scale: log}
        c2: {lower: 0.00001, upper: 5, scale: log}
        c3: {lower: 0.1, upper: 50, scale: log}
        c4: {lower: 0.001, upper: 20, scale: log}
        c5: {lower: 0.1, upper: 20, scale: log}
        k1: {lower: 0.001, upper: 300, scale: log}
        k2: {lower: 0.01, upper: 500, scale: log}
        k3: {lower: 0.001, upper: 20, scale: log}
        k4: {lower: 0.01, upper: 50, scale: log}
        gamma: {lower: 0.001, upper: 2, scale: log}
        zeta: {lower: 0.001, upper: 2, scale: log}
      cost:
        scenarios: [balance, track, robust_dist, robust_payload, robust_dist_balance, robust_payload_balance]
        weights: [2, 1, 0.5, 0.5, 0.5, 0.5]
        terms: {settle_all: 1, overshoot_alpha: 2, itae_alpha: 0.5}
        requirements:
          settle_all: {max: 2.95, weight: 1000}
          # A goal: no set found meets it together with settling by 2.95 s
          # (reports/paper/README.md), so missing it does not fail the tune.
          overshoot_alpha: {max: 0.4, weight: 20, goal: true}
      # 16 starts close around the set so far, raced with forks as the
      # balancing stage is: starts and forks drawn closer than this (0.03 and
      # 0.01) or wider (0.1 and 0.05) left the seeds further apart.
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 400}
      starts: 16
      start_spread: 0.05
      fork_spread: 0.02
