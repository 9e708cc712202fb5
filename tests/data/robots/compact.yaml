# A synthetic robot of the robot job's envelope (docs/robot.md), as twbmr
# identify writes its result; the plant is given directly, not fitted.
parameters:
  m_p: {value: 24, std: 0.072}
  J: {value: 0.02, std: 6.0e-05}
  I_B: {value: 0.1, std: 0.002}
  c: {value: 0.3, std: 0.0003}
  sensors.bias.alpha: {value: -0.006, std: 2.0e-05}
  sensors.delay: {value: 0, std: 0.03}
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 24, m_w: 2.0, J: 0.02, K: 0.015, I_A: 0.005, I_B: 0.1, I_C: 0.002, g: 9.81, c: 0.3}
sensors:
  delay: 0
  bias: {alpha: -0.006}
actuator: {time_constant: 0}
