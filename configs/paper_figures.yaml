# The paper's figures (Nguyen et al., Section 4) that
# `twbmr report configs/paper.yaml --figures configs/paper_figures.yaml`
# draws from the runs of its scenarios; the keys are in io/figures_file.h.
figures:
  - file: fig3_balance.png
    heading: "Fig. 3: Balancing from alpha(0) = {balance.alpha0} rad"
    title: "Balancing from alpha(0) = {balance.alpha0} rad"
    layout: [2, 1]
    panels:
      - ylabel: position error (m)
        curves:
          - {scenario: balance, y: e_x, title: e_x}
          - {scenario: balance, y: e_y, title: e_y}
      - ylabel: v (m/s), alpha (rad)
        curves:
          - {scenario: balance, y: v, title: v (m/s)}
          - {scenario: balance, y: alpha, title: alpha (rad)}
  - file: fig4_track.png
    heading: "Fig. 4: Tracking a {track.V_d} m/s line from ({track.x0}, {track.y0})"
    title: "Tracking a {track.V_d} m/s line from ({track.x0}, {track.y0})"
    layout: [2, 2]
    panels:
      - title: path
        xlabel: x (m)
        ylabel: y (m)
        curves:
          - {scenario: track, x: x, y: y, title: robot}
          - {scenario: track, x: x_d, y: y_d, title: reference, dashed: true}
      - title: errors
        ylabel: error (m, rad)
        curves:
          - {scenario: track, y: e_x, title: e_x (m)}
          - {scenario: track, y: e_y, title: e_y (m)}
          - {scenario: track, y: e_beta, title: e_beta (rad)}
      - {title: speed, ylabel: v (m/s), curves: [{scenario: track, y: v, title: v}]}
      - {title: tilt, ylabel: alpha (rad), curves: [{scenario: track, y: alpha, title: alpha}]}
  - file: fig5_disturbance.png
    heading: "Fig. 5: tracking under {robust_dist.disturbance}"
    layout: [2, 1]
    panels:
      - ylabel: alpha (rad)
        curves:
          - {scenario: robust_dist, y: alpha, title: "alpha, robust_dist"}
          - {scenario: track, y: alpha, title: "alpha, nominal"}
      - ylabel: beta (rad)
        curves:
          - {scenario: robust_dist, y: beta, title: "beta, robust_dist"}
          - {scenario: track, y: beta, title: "beta, nominal"}
  - file: fig6_payload.png
    heading: "Fig. 6: {robust_payload.disturbance} and m_p = {robust_payload.m_p} kg"
    layout: [2, 1]
    panels:
      - ylabel: alpha (rad)
        curves:
          - {scenario: robust_payload, y: alpha, title: "alpha, robust_payload"}
          - {scenario: track, y: alpha, title: "alpha, nominal"}
      - ylabel: beta (rad)
        curves:
          - {scenario: robust_payload, y: beta, title: "beta, robust_payload"}
          - {scenario: track, y: beta, title: "beta, nominal"}
  - file: fig7_compare.png
    heading: "Fig. 7: FTSMC against HSMC with the same gains"
    title: "FTSMC against HSMC, alpha(0) = {compare.alpha0} rad, beta(0) = {compare.beta0} rad"
    layout: [2, 2]
    panels:
      - title: "{compare.disturbance}"
        ylabel: alpha (rad)
        curves:
          - {scenario: compare, y: alpha, title: FTSMC}
          - {scenario: compare_hsmc, y: alpha, title: HSMC}
      - title: "{compare_dist.disturbance}"
        ylabel: alpha (rad)
        curves:
          - {scenario: compare_dist, y: alpha, title: FTSMC}
          - {scenario: compare_dist_hsmc, y: alpha, title: HSMC}
      - title: "{compare.disturbance}"
        ylabel: beta (rad)
        curves:
          - {scenario: compare, y: beta, title: FTSMC}
          - {scenario: compare_hsmc, y: beta, title: HSMC}
      - title: "{compare_dist.disturbance}"
        ylabel: beta (rad)
        curves:
          - {scenario: compare_dist, y: beta, title: FTSMC}
          - {scenario: compare_dist_hsmc, y: beta, title: HSMC}
  # Thin lines, so that chattering torques read as a band, beside a zoom on
  # the first half second where the reaching phase is.
  - file: torques.png
    heading: Wheel torques
    layout: [2, 2]
    panels:
      - title: balance
        ylabel: torque (N m)
        curves: [{scenario: balance, y: T_L, title: T_L, thin: true}, {scenario: balance, y: T_R, title: T_R, thin: true}]
      - title: balance, first 0.5 s
        ylabel: torque (N m)
        xrange: [0, 0.5]
        curves: [{scenario: balance, y: T_L, title: T_L, thin: true}, {scenario: balance, y: T_R, title: T_R, thin: true}]
      - title: track
        ylabel: torque (N m)
        curves: [{scenario: track, y: T_L, title: T_L, thin: true}, {scenario: track, y: T_R, title: T_R, thin: true}]
      - title: track, first 0.5 s
        ylabel: torque (N m)
        xrange: [0, 0.5]
        curves: [{scenario: track, y: T_L, title: T_L, thin: true}, {scenario: track, y: T_R, title: T_R, thin: true}]
# What scripts/paper.sh draws into the report's folder before the report.
pictures:
  - {file: pareto/sweep.png, heading: "Settling time against the overshoot bound (twbmr sweep, pareto/sweep.csv)"}
  - {file: torque_limit/sweep.png, heading: "Settling time against the per-wheel torque limit (twbmr sweep, torque_limit/sweep.csv)"}
  - {file: poles/tilt.png, heading: "Linear designs against the initial tilt (twbmr poles --tilts, poles/tilt.csv)"}
  - {file: identify/fit.png, heading: "Identification fit (twbmr identify, identify/report.md)"}
