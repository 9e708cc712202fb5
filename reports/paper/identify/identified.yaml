# Plant parameters identified by twbmr identify.
parameters:
  m_p: {value: 30.055705474697223, std: 0.07625407723781752}
  J: {value: 0.029950629771546593, std: 5.513947465008734e-05}
  I_B: {value: 0.00628968288985471, std: 0.002891172012004737}
  c: {value: 0.9001655655496744, std: 0.0007284922996680979}
initial: {m_p: 20, J: 0.01, I_B: 0.01, c: 0.3}
correlation:
  names: [m_p, J, I_B, c]
  matrix:
    - [1.000000, -0.090262, -0.128586, -0.365282]
    - [-0.090262, 1.000000, -0.115014, 0.059282]
    - [-0.128586, -0.115014, 1.000000, 0.173161]
    - [-0.365282, 0.059282, 0.173161, 1.000000]
fit:
  method: equation_error
  residuals: 29703
  iterations: 7
  termination: CONVERGENCE
  initial_cost: 699647.1449707377
  final_cost: 14064.16815821064
  condition: 426.3961617099335
  covariance: sparse_qr+newey_west
  std_scale: 1
  rms: {translation: 0.9147488017793931, pitch: 0.934651125276182, yaw: 0.943751397364809}
interrupted: false
warnings:
  - "I_B is poorly determined: 0.00629 +- 0.0029 (46 %)"
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 30.055705474697223, m_w: 2, J: 0.029950629771546593, K: 0.015, I_A: 0.005, I_B: 0.00628968288985471, I_C: 0.002, g: 9.81, c: 0.9001655655496744}
job: "configs/identify.yaml"
job_hash: fnv1a64:df94b896aafd91bf
log: "configs/logs/excited.csv"
log_hash: fnv1a64:50ac6a424e58ae44
versions: {twbmr: 0.1.0, ceres: 2.1.0}
