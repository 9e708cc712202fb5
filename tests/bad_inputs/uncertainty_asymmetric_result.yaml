parameters:
  m_p: {value: 30, std: 0.1}
  c: {value: 0.9, std: 0.01}
correlation:
  names: [m_p, c]
  matrix:
    - [1.0, 0.2]
    - [0.5, 1.0]
