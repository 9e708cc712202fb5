# Plant parameters identified by twbmr identify.
parameters:
  m_p: {value: 30.05570547480855, std: 0.07625407724454071}
  J: {value: 0.029950629771706323, std: 5.5139474634803074e-05}
  I_B: {value: 0.00628968295144621, std: 0.002891172016777886}
  c: {value: 0.900165565557463, std: 0.0007284922996915913}
initial: {m_p: 20.0, J: 0.01, I_B: 0.01, c: 0.3}
correlation:
  names: [m_p, J, I_B, c]
  matrix:
    - [1.0, -0.09026153866997709, -0.12858562113956992, -0.36528168214433354]
    - [-0.09026153866997702, 1.0, -0.1150136178263277, 0.05928157612756366]
    - [-0.12858562113956992, -0.11501361782632787, 1.0, 0.17316138024791058]
    - [-0.3652816821443335, 0.059281576127563664, 0.17316138024791058, 1.0]
fit:
  method: equation_error
  residuals: 29703
  iterations: 7
  termination: CONVERGENCE
  initial_cost: 699647.144991808
  final_cost: 14064.168164954346
  condition: 426.3961575595853
  covariance: sparse_qr+newey_west
  std_scale: 1.0
  rms: {translation: 0.9147488017941082, pitch: 0.9346511257473049, yaw: 0.9437513973926676}
interrupted: false
warnings:
  - "the estimates depend most on the fixed K: a 10 % error in it moves J by 6.52 of its std; if it is a CAD value, give identify.consider: {K: {relative: {std: ...}}} so that the stds carry it"
  - "I_B is poorly determined: 0.00629 +- 0.0029 (46 %)"
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 30.05570547480855, m_w: 2.0, J: 0.029950629771706323, K: 0.015, I_A: 0.005, I_B: 0.00628968295144621, I_C: 0.002, g: 9.81, c: 0.900165565557463}
job: "configs/identify.yaml"
job_hash: fnv1a64:3928d837a2947e41
log: "configs/logs/excited.csv"
log_hash: fnv1a64:48d337beb94eb0a0
versions: {twbmr: "0.1.0", ceres: "2.1.0"}
