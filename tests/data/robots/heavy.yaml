# A synthetic robot just outside the robot job's envelope (docs/robot.md),
# as twbmr identify writes its result; the plant is given directly, not
# fitted, and its motors give 90 N m per wheel (their datasheet value, which
# identify cannot tell and its user adds to the file).
parameters:
  m_p: {value: 45, std: 0.135}
  J: {value: 0.04, std: 0.00012}
  I_B: {value: 1.25, std: 0.025}
  c: {value: 1.0, std: 0.001}
  sensors.bias.alpha: {value: -0.004, std: 2.0e-05}
  actuator.time_constant: {value: 0.002, std: 2e-05}
  sensors.delay: {value: 1, std: 0.03}
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 45, m_w: 2.0, J: 0.04, K: 0.015, I_A: 0.005, I_B: 1.25, I_C: 0.002, g: 9.81, c: 1.0}
sensors:
  delay: 1
  bias: {alpha: -0.004}
actuator: {time_constant: 0.002, torque_limit: 90}
