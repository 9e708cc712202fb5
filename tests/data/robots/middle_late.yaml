# A synthetic robot of the robot job's envelope (docs/robot.md), as twbmr
# identify writes its result; the plant is given directly, not fitted.
parameters:
  m_p: {value: 32, std: 0.096}
  J: {value: 0.03, std: 9e-05}
  I_B: {value: 0.6, std: 0.012}
  c: {value: 1.0, std: 0.001}
  sensors.bias.alpha: {value: 0.003, std: 2.0e-05}
  actuator.time_constant: {value: 0.004, std: 4e-05}
  sensors.delay: {value: 4, std: 0.03}
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 32, m_w: 2.0, J: 0.03, K: 0.015, I_A: 0.005, I_B: 0.6, I_C: 0.002, g: 9.81, c: 1.0}
sensors:
  delay: 4
  bias: {alpha: 0.003}
actuator: {time_constant: 0.004}
