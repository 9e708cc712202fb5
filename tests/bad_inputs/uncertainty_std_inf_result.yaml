parameters:
  m_p: {value: 30, std: .inf}
