# A synthetic robot of the robot job's envelope (docs/robot.md), as twbmr
# identify writes its result; the plant is given directly, not fitted.
parameters:
  m_p: {value: 50, std: 0.15}
  J: {value: 0.045, std: 0.000135}
  I_B: {value: 1.0, std: 0.02}
  c: {value: 1.5, std: 0.0015}
  sensors.bias.alpha: {value: -0.006, std: 2.0e-05}
  sensors.delay: {value: 0, std: 0.03}
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 50, m_w: 2.0, J: 0.045, K: 0.015, I_A: 0.005, I_B: 1.0, I_C: 0.002, g: 9.81, c: 1.5}
sensors:
  delay: 0
  bias: {alpha: -0.006}
actuator: {time_constant: 0}
