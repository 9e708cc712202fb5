plant: {m_p: 27, c: 0.7}
controller: {type: ftsmc, Ts: 0.001}
identify:
  log: log_robot_header_twice.csv
  columns:
    t: time_s
    v: speed_mps
    alpha: {column: pitch_deg, scale: 0.017453292519943295}
    alpha_dot: {column: pitch_rate_dps, scale: 0.017453292519943295}
    beta_dot: {column: yaw_rate_dps, scale: 0.017453292519943295}
    T_L: torque_left_Nm
    T_R: torque_right_Nm
  free:
    m_p: {initial: 20, lower: 5, upper: 80}
