parameters:
  m_p: {value: 30, std: 0.1}
  c: {value: 0.9, std: 0.01}
correlation:
  names: [m_p, c]
  matrix:
    - [100, 0.0]
    - [0.0, 1.0]
