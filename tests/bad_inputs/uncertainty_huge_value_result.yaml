parameters:
  m_p: {value: 1.0e+308, std: 1.0e+300}
  c: {value: 0.9, std: 0.01}
