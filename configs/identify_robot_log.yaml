# Identifying a robot from its log as the robot writes it: its firmware's
# column names, degrees, a jittering clock, readings that arrive late and a
# pitch reading with a bias, torques that reach the wheels through the
# motor's lag. The log configs/logs/robot.csv was made by the `log:` section
# below (the scenario's plant, sensors and actuator are the "true" robot):
#   build/twbmr log configs/identify_robot_log.yaml --columns-of configs/identify_robot_log.yaml --out configs/logs/robot.csv
# and is identified with
#   build/twbmr identify configs/identify_robot_log.yaml --out configs/robot_log_identified.yaml
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015,
        I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
# The robot set (reports/robot/gains.yaml) with its filter.
controller: {type: ftsmc, Ts: 0.001, boundary_layer: 0.1616796929592465, torque_limit: 50,
             lowpass: {v: 4.135922443636074, alpha_dot: 166.53562897223696, beta_dot: 128.78116637123847}}
gains: {kx: 0.8155915743264568, kbeta: 5.11432588034109, c1: 1.0e-05, c2: 1.0e-05, c3: 3.3535718124539846, c4: 0.0010065372751502963, c5: 2.780409110503015, k1: 5.840335873770111, k2: 0.045372460959389384, k3: 2.7719047171811306, k4: 0.21204914919049478, gamma: 0.05453369865015898, zeta: 0.06575990979480237}
scenarios:
  - name: robot_log
    duration: 12
    initial: {alpha: 0.05}
    reference: {type: hold}
    plant: {m_p: 31, c: 0.85, J: 0.028, I_B: 0.008}
    # A finer integrator than identification's one RK4 step per sample.
    controller: {substeps: 4}
    excitation:
      u1: {amplitude: 20, f_min: 0.2, f_max: 8, components: 12}
      u2: {amplitude: 3, f_min: 0.2, f_max: 8, components: 12}
    sensors:
      noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
      bias: {alpha: 0.012}
      delay: 3
      seed: 7
    actuator: {time_constant: 0.004}
log:
  scenario: robot_log
  seed: 1
  jitter: 0.00015
identify:
  log: logs/robot.csv
  columns:
    t: time_s
    v: speed_mps
    alpha: {column: pitch_deg, scale: 0.017453292519943295}
    alpha_dot: {column: pitch_rate_dps, scale: 0.017453292519943295}
    beta_dot: {column: yaw_rate_dps, scale: 0.017453292519943295}
    T_L: torque_left_Nm
    T_R: torque_right_Nm
  method: multiple_shooting
  latency: {max: 10}
  free:
    m_p: {initial: 20, lower: 5, upper: 80}
    c:   {initial: 0.3, lower: 0, upper: 5}
    J:   {initial: 0.01, lower: 0, upper: 1}
    I_B: {initial: 0.01, lower: 0, upper: 1}
    sensors.bias.alpha: {initial: 0, lower: -0.05, upper: 0.05}
    actuator.time_constant: {initial: 0.002, lower: 0, upper: 0.05}
  noise: {alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
