# Identification of a robot's motors and gearboxes (docs/identification.md,
# "The motor and the gearbox"): the job states the datasheet's motor and a
# guess of the friction; the robot that made the log has a weaker motor on a
# current loop and more friction (the `excited` scenario's actuator). Its
# multisine drives the motors into their voltage limit at many wheel speeds,
# which is what tells the stall torque and the no-load speed apart. Make the
# log with
#   build/twbmr log configs/identify_motor.yaml --out configs/logs/motor.csv
# and identify with
#   build/twbmr identify configs/identify_motor.yaml --out motor_identified.yaml
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 27, m_w: 2, J: 0.0225, K: 0.015,
        I_A: 0.005, I_B: 0.005, I_C: 0.002, g: 9.81, c: 0.7}
controller: {type: ftsmc, Ts: 0.001}
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
# The datasheet's motor at the wheel, and a guess of the gearbox's friction:
# where the fit starts.
actuator:
  motor: {stall_torque: 50, no_load_speed: 20, drive: current}
  friction: {coulomb: 0.3}
scenarios:
  - name: excited
    duration: 10
    initial: {alpha: 0.1}
    reference: {type: hold}
    plant: {m_p: 30, c: 0.9, J: 0.03}
    actuator:
      motor: {stall_torque: 45, no_load_speed: 22, drive: current}
      friction: {coulomb: 0.6}
    # 60 N m of multisine on u1: the wheels ask for more than the motors give
    # in about 6 % of the samples, at speeds up to several rad/s.
    excitation:
      u1: {amplitude: 60, f_min: 0.2, f_max: 8, components: 12}
      u2: {amplitude: 10, f_min: 0.2, f_max: 8, components: 12}
log:
  scenario: excited
  seed: 1
  noise: {x: 0.005, y: 0.005, beta: 0.002, alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
# The motor acts through the wheels' speed along the run: multiple shooting.
identify:
  log: logs/motor.csv
  method: multiple_shooting
  free:
    m_p: {initial: 20, lower: 5, upper: 80}
    c:   {initial: 0.3, lower: 0, upper: 5}
    J:   {initial: 0.01, lower: 0, upper: 1}
    actuator.motor.stall_torque: {lower: 5, upper: 500}
    actuator.motor.no_load_speed: {lower: 1, upper: 200}
    actuator.friction.coulomb: {lower: 0, upper: 10}
  noise: {alpha: 0.002, v: 0.005, alpha_dot: 0.01, beta_dot: 0.01}
