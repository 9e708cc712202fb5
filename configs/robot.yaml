# A robot job to copy for one's own robot (docs/identification.md marks the
# keys to change). As shipped, the robot of the identification example
# (configs/identify.yaml): its plant
# identified from configs/logs/excited.csv (configs/robot_identified.yaml,
# written by `twbmr identify configs/identify.yaml --out configs/robot_identified.yaml`),
# its sensors, 2 samples of delay, a pitch bias it cannot know (drawn),
# 50 N m per wheel and its motor's lag, 5 ms from the datasheet. The set must
# hold with torques a motor driver takes: a bounded torque rate in steady
# state (chatter_u1_late, over each run's second half) and little time at the
# limit (saturation). Tune with
#   build/twbmr tune configs/robot.yaml --identified configs/robot_identified.yaml --out reports/robot
# and verify on fresh plants with
#   build/twbmr robustness configs/robot.yaml --identified configs/robot_identified.yaml --gains reports/robot/gains.yaml --samples 1000
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015,
        I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
# The measurement filter starts at 50 Hz on the rates and the speed and at
# 20 Hz on the pose (x, y, beta): the kinematic law's references are
# differenced over one sample, which turns 5 mm of position noise into
# torque steps unless the pose is filtered. Tuning moves every cutoff.
controller: {type: ftsmc, Ts: 0.001, boundary_layer: 0.1, torque_limit: 50,
             lowpass: {x: 20, y: 20, beta: 20, alpha_dot: 50, beta_dot: 50, v: 50}}
# The motor with its current loop: the torque follows the command with this lag.
actuator: {time_constant: 0.005}
# Where the stages start before they screen: the paper's published set, one
# start among the screened ones, not the search's answer. The stages find a
# set for the identified robot from its plant alone (docs/robot.md).
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
sensors:
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
  delay: 2
  seed: 1
scenarios:
  - name: balance
    duration: 4
    initial: {alpha: 0.5}
    reference: {type: hold}
    sensors:
      noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
      delay: 2
  - name: track
    duration: 5
    initial: {x: -1, y: -1, alpha: 0.2}
    reference: {type: line, v: 1.0, heading: 0}
    sensors:
      noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
      delay: 2
  - name: disturbed
    duration: 4
    initial: {alpha: 0.5}
    reference: {type: hold}
    disturbance: {channel: u1, amplitude: 1.0, frequency: 40, phase: 0}
    sensors:
      noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
      delay: 2
# The identified estimates, widened threefold (models are never that good),
# and what the log cannot tell, relative to the nominal plant so that it
# follows the robot that --identified names.
uncertainty:
  samples: 64
  seed: 1
  identified: {file: robot_identified.yaml, scale: 3}
  parameters:
    I_A: {relative: {std: 0.3}}
    I_C: {relative: {std: 0.3}}
    K:   {relative: {std: 0.3}}
    m_w: {relative: {std: 0.05}}
  # What a log cannot know and a batch of robots does not share, around each
  # scenario's own value (the identified one with --identified): the IMU's
  # pitch bias, unknown in sign, moves with temperature and mounting by up to
  # 0.01 rad (drawn to 0.012, a margin for 8 samples to reach it), the
  # loop's latency by a sample either way, the motor's lag by 30 %.
  drift:
    sensors.bias.alpha: {uniform: {lower: -0.012, upper: 0.012}}
    sensors.delay: {offsets: [-1, 0, 1], probabilities: [0.25, 0.5, 0.25]}
    actuator.time_constant: {relative: {std: 0.3}}
# Hierarchically, as the paper's Section 3.3 tunes: the balancing loop on
# the identified robot (its sensors, latency, bias and lag), then the
# heading and the kinematic loop, then everything over drawn plants, biases,
# latencies and lags. The first two are screened and raced because nothing
# is known of where a set for this robot lies; the robust stage starts
# close around what they found.
tuning:
  seed: 1
  stages:
    - name: balancing
      free:
        kx:    {lower: 0.05, upper: 5, scale: log}
        c1:    {lower: 1.0e-05, upper: 5, scale: log}
        c2:    {lower: 1.0e-05, upper: 5, scale: log}
        c3:    {lower: 0.1, upper: 50, scale: log}
        c4:    {lower: 0.001, upper: 20, scale: log}
        k1:    {lower: 0.001, upper: 50, scale: log}
        k2:    {lower: 0.01, upper: 500, scale: log}
        gamma: {lower: 0.01, upper: 5, scale: log}
        zeta:  {lower: 0.01, upper: 5, scale: log}
        boundary_layer:    {lower: 0.01, upper: 5, scale: log}
        lowpass.alpha_dot: {lower: 2, upper: 200, scale: log}
        lowpass.v:         {lower: 2, upper: 200, scale: log}
      cost:
        scenarios: [balance]
        terms: {settle_all: 1, itae_alpha: 0.5, overshoot_alpha: 1}
        requirements:
          settle_all: {max: 2.5, weight: 1000}
          chatter_u1_late: {max: 3000, weight: 2}
          saturation: {max: 0.05, weight: 20}
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 300}
      screen: 6000
      starts: 16
      fork_spread: 0.02
    - name: nominal
      # Every gain together on the identified robot, balancing and
      # tracking: screened close around the balancing stage's set, then
      # raced as the balancing stage is.
      free:
        kx:    {lower: 0.05, upper: 5, scale: log}
        c1:    {lower: 1.0e-05, upper: 5, scale: log}
        c2:    {lower: 1.0e-05, upper: 5, scale: log}
        c3:    {lower: 0.1, upper: 50, scale: log}
        c4:    {lower: 0.001, upper: 20, scale: log}
        k1:    {lower: 0.001, upper: 50, scale: log}
        k2:    {lower: 0.01, upper: 500, scale: log}
        kbeta: {lower: 0.1, upper: 20, scale: log}
        gamma: {lower: 0.01, upper: 5, scale: log}
        zeta:  {lower: 0.01, upper: 5, scale: log}
        c5:    {lower: 0.1, upper: 20, scale: log}
        k3:    {lower: 0.001, upper: 50, scale: log}
        k4:    {lower: 0.01, upper: 100, scale: log}
        lowpass.x:         {lower: 1, upper: 200, scale: log}
        lowpass.y:         {lower: 1, upper: 200, scale: log}
        lowpass.beta:      {lower: 1, upper: 200, scale: log}
        lowpass.beta_dot:  {lower: 2, upper: 200, scale: log}
      cost:
        scenarios: [balance, track]
        terms: {settle_all: 1, itae_alpha: 0.5, itae_e_x: 0.5, itae_e_y: 0.5, overshoot_alpha: 1}
        requirements:
          settle_all: {max: 2.7, weight: 1000}
          chatter_u1_late: {max: 3000, weight: 2}
          chatter_u2_late: {max: 3000, weight: 2}
          saturation: {max: 0.04, weight: 20}
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 300}
      screen: 3000
      start_spread: 0.4
      starts: 16
      fork_spread: 0.02
    - name: robust
      free:
        kx:    {lower: 0.05, upper: 5, scale: log}
        c1:    {lower: 1.0e-05, upper: 5, scale: log}
        c2:    {lower: 1.0e-05, upper: 5, scale: log}
        c3:    {lower: 0.1, upper: 50, scale: log}
        c4:    {lower: 0.001, upper: 20, scale: log}
        k1:    {lower: 0.001, upper: 50, scale: log}
        k2:    {lower: 0.01, upper: 500, scale: log}
        kbeta: {lower: 0.1, upper: 20, scale: log}
        gamma: {lower: 0.01, upper: 5, scale: log}
        zeta:  {lower: 0.01, upper: 5, scale: log}
        c5:    {lower: 0.1, upper: 20, scale: log}
        k3:    {lower: 0.001, upper: 50, scale: log}
        k4:    {lower: 0.01, upper: 100, scale: log}
        boundary_layer:    {lower: 0.01, upper: 5, scale: log}
        lowpass.alpha_dot: {lower: 2, upper: 200, scale: log}
        lowpass.beta_dot:  {lower: 2, upper: 200, scale: log}
        lowpass.v:         {lower: 2, upper: 200, scale: log}
        lowpass.x:         {lower: 1, upper: 200, scale: log}
        lowpass.y:         {lower: 1, upper: 200, scale: log}
        lowpass.beta:      {lower: 1, upper: 200, scale: log}
      cost:
        scenarios: [balance, track, disturbed]
        # Tuning holds a requirement asked with probability 0.95 in every one
        # of 64 samples (fewer than 73 cannot show 0.95, objectives/cost.h):
        # a set that meets it so meets 0.95 on fresh samples with 96 %
        # confidence (1 - 0.95^64).
        samples: 64
        aggregate: mean
        terms: {settle_all: 1, itae_alpha: 0.5, overshoot_alpha: 1}
        requirements:
          settle_all: {max: 2.8, weight: 100, probability: 0.95}
          chatter_u1_late: {max: 3500, weight: 2, probability: 0.95}
          chatter_u2_late: {max: 3500, weight: 2, probability: 0.95}
          saturation: {max: 0.05, weight: 20, probability: 0.95}
      optimizers:
        - {algorithm: LN_SBPLX, max_evals: 800, initial_step: 0.05}
      # Close around the set the first two stages found.
      starts: 3
      start_spread: 0.05
      halving: false
# No sample falls (a fall meets no requirement; alpha stays under 1.5 rad in
# every sample), settling by 3 s, a steady torque rate under 7 kN m/s and at
# most 5 % of the samples at the torque limit, each with probability 0.95.
robustness:
  scenarios: [balance, track, disturbed]
  requirements:
    max_abs_alpha: {max: 1.5, probability: 1.0}
    settle_all: {max: 3.0, probability: 0.95}
    chatter_u1_late: {max: 7000, probability: 0.95}
    chatter_u2_late: {max: 7000, probability: 0.95}
    saturation: {max: 0.05, probability: 0.95}
