# Plant parameters identified by twbmr identify.
parameters:
  m_p: {value: 30.055705474697216, std: 0.07625407723781845}
  J: {value: 0.029950629771546663, std: 5.5139474650087336e-05}
  I_B: {value: 0.006289682889853719, std: 0.0028911720120047423}
  c: {value: 0.9001655655496744, std: 0.0007284922996680965}
initial: {m_p: 20.0, J: 0.01, I_B: 0.01, c: 0.3}
correlation:
  names: [m_p, J, I_B, c]
  matrix:
    - [1.0, -0.0902615395466271, -0.12858562121281472, -0.36528168204929573]
    - [-0.0902615395466271, 1.0, -0.11501361642356855, 0.059281576855184176]
    - [-0.12858562121281486, -0.11501361642356857, 1.0, 0.17316137974195817]
    - [-0.36528168204929573, 0.059281576855184155, 0.17316137974195825, 1.0]
fit:
  method: equation_error
  residuals: 29703
  iterations: 7
  termination: CONVERGENCE
  initial_cost: 699647.1449707379
  final_cost: 14064.16815821065
  condition: 426.3961617072613
  covariance: sparse_qr+newey_west
  std_scale: 1.0
  rms: {translation: 0.9147488017793931, pitch: 0.9346511252761815, yaw: 0.943751397364809}
interrupted: false
warnings:
  - "I_B is poorly determined: 0.00629 +- 0.0029 (46 %)"
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 30.055705474697216, m_w: 2.0, J: 0.029950629771546663, K: 0.015, I_A: 0.005, I_B: 0.006289682889853719, I_C: 0.002, g: 9.81, c: 0.9001655655496744}
job: "configs/identify.yaml"
job_hash: fnv1a64:3928d837a2947e41
log: "configs/logs/excited.csv"
log_hash: fnv1a64:50ac6a424e58ae44
versions: {twbmr: "0.1.0", ceres: "2.1.0"}
