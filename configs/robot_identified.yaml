# Plant parameters identified by twbmr identify.
parameters:
  m_p: {value: 30.055705474697223, std: 0.07625407723781752}
  J: {value: 0.029950629771546593, std: 5.513947465008734e-05}
  I_B: {value: 0.00628968288985471, std: 0.002891172012004737}
  c: {value: 0.9001655655496744, std: 0.0007284922996680979}
initial: {m_p: 20.0, J: 0.01, I_B: 0.01, c: 0.3}
correlation:
  names: [m_p, J, I_B, c]
  matrix:
    - [1.0, -0.09026153954662858, -0.1285856212128116, -0.3652816820493]
    - [-0.0902615395466286, 1.0, -0.11501361642356851, 0.05928157685518393]
    - [-0.12858562121281172, -0.1150136164235686, 1.0, 0.17316137974195628]
    - [-0.36528168204929995, 0.05928157685518393, 0.1731613797419563, 1.0]
fit:
  method: equation_error
  residuals: 29703
  iterations: 7
  termination: CONVERGENCE
  initial_cost: 699647.1449707377
  final_cost: 14064.16815821064
  condition: 426.3961617099335
  covariance: sparse_qr+newey_west
  std_scale: 1.0
  rms: {translation: 0.9147488017793931, pitch: 0.934651125276182, yaw: 0.943751397364809}
interrupted: false
warnings:
  - "I_B is poorly determined: 0.00629 +- 0.0029 (46 %)"
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 30.055705474697223, m_w: 2.0, J: 0.029950629771546593, K: 0.015, I_A: 0.005, I_B: 0.00628968288985471, I_C: 0.002, g: 9.81, c: 0.9001655655496744}
job: "configs/identify.yaml"
job_hash: fnv1a64:df94b896aafd91bf
log: "configs/logs/excited.csv"
log_hash: fnv1a64:50ac6a424e58ae44
versions: {twbmr: "0.1.0", ceres: "2.1.0"}
