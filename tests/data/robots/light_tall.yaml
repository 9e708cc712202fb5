# A synthetic robot of the robot job's envelope (docs/robot.md), as twbmr
# identify writes its result; the plant is given directly, not fitted.
parameters:
  m_p: {value: 15, std: 0.045}
  J: {value: 0.012, std: 3.6e-05}
  I_B: {value: 1.5, std: 0.03}
  c: {value: 2.0, std: 0.002}
  sensors.bias.alpha: {value: 0.004, std: 2.0e-05}
  actuator.time_constant: {value: 0.008, std: 8e-05}
  sensors.delay: {value: 1, std: 0.03}
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 15, m_w: 2.0, J: 0.012, K: 0.015, I_A: 0.005, I_B: 1.5, I_C: 0.002, g: 9.81, c: 2.0}
sensors:
  delay: 1
  bias: {alpha: 0.004}
actuator: {time_constant: 0.008}
