parameters:
  m_p: {value: 30, std: 0.1}
  c: {value: 0.9, std: 0.01}
  J: {value: 0.03, std: 0.001}
correlation:
  names: [m_p, c, J]
  matrix:
    - [1.0, 0.9, -0.9]
    - [0.9, 1.0, 0.9]
    - [-0.9, 0.9, 1.0]
