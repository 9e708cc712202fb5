# The robot job's set as tuned for an ideal actuator, without a measurement
# filter (lowpass: {} keeps it unfiltered under a job that filters), kept as
# the reference the motor-aware set is compared with.
gains: {kx: 1.0643166602268495, kbeta: 5.4423303957416485, c1: 1.0e-05, c2: 1.0e-05, c3: 3.3465353133137277, c4: 0.0011696160398231052, c5: 2.07, k1: 8.743153644735443, k2: 1.1532742074628015, k3: 1.28, k4: 14.6, gamma: 0.0605004065436476, zeta: 0.050220316611529675}
controller: {boundary_layer: 0.1, eps: 0.001, lowpass: {}}
plant: {D: 0.6, L: 0.5, R: 0.15, m_p: 30.055705474697223, m_w: 2.0, J: 0.029950629771546593, K: 0.015, I_A: 0.005, I_B: 0.00628968288985471, I_C: 0.002, g: 9.81, c: 0.9001655655496744}
start_gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
cost: 8.620001556102427
interrupted: false
evaluations: 3600
seed: 1
job: "configs/robot.yaml"
job_hash: fnv1a64:371d452183a49d51
versions: {twbmr: "0.1.0", nlopt: "2.7.1"}
stages:
  - {name: robust, cost: 8.620001556102427, evaluations: 3600, best_start: 1, termination: [MAXEVAL_REACHED, MAXEVAL_REACHED]}
metrics:
  balance: {outcome: completed, iae_e_x: 0.46771463166164184, ise_e_x: 0.1666579777046153, itae_e_x: 0.3588979282190142, settle_e_x: 1.5, iae_e_y: 0.0003890211372495342, ise_e_y: 4.2100153646030426e-08, itae_e_y: 0.0008424555069406939, settle_e_y: 0.0, iae_e_beta: 0.0003722324370390957, ise_e_beta: 5.5679175885006875e-08, itae_e_beta: 0.000656533015055308, settle_e_beta: 0.0, iae_alpha: 0.22521859466521713, ise_alpha: 0.042626551539743665, itae_alpha: 0.1594923962193652, settle_alpha: 2.121, iae_v: 1.0430869157367255, ise_v: 1.0152561198467314, itae_v: 0.6730401933656087, settle_v: 2.001, settle_all: 2.121, overshoot_alpha: 0.251365858133122, max_abs_alpha: 0.5, effort: 533.2310862387841, peak_torque: 50.0, chatter_u1: 11704.03662819434, chatter_u2: 7495.351518706587, t_end: 4.0}
  track: {outcome: completed, iae_e_x: 1.1137374340721102, ise_e_x: 1.08490416219477, itae_e_x: 0.7397567026291454, settle_e_x: 1.6500000000000001, iae_e_y: 0.5941213311482771, ise_e_y: 0.29881214672946027, itae_e_y: 0.36153504280460336, settle_e_y: 1.633, iae_e_beta: 0.40068933623758085, ise_e_beta: 0.09664116604707171, itae_e_beta: 0.37288273250084253, settle_e_beta: 2.527, iae_alpha: 0.7832973534899309, ise_alpha: 0.4518031008133956, itae_alpha: 0.5723226519016408, settle_alpha: 2.4, iae_v: 3.25358385892235, ise_v: 9.997769458059627, itae_v: 2.2235491514543635, settle_v: 2.86, settle_all: 2.86, overshoot_alpha: 0.7305137684093105, max_abs_alpha: 0.8809816943823515, effort: 4702.295273344936, peak_torque: 50.0, chatter_u1: 16372.340891157946, chatter_u2: 23925.3610186946, t_end: 5.0}
  disturbed: {outcome: completed, iae_e_x: 0.518062175827303, ise_e_x: 0.17474741246028372, itae_e_x: 0.4544718517793536, settle_e_x: 1.677, iae_e_y: 0.00022720654689387782, ise_e_y: 1.498109576717772e-08, itae_e_y: 0.00048436427748309535, settle_e_y: 0.0, iae_e_beta: 0.0003504354008492706, ise_e_beta: 4.810495023528492e-08, itae_e_beta: 0.000648437449785265, settle_e_beta: 0.0, iae_alpha: 0.21941072691686686, ise_alpha: 0.041148482226637466, itae_alpha: 0.15367340944405275, settle_alpha: 2.102, iae_v: 1.0194478826661033, ise_v: 0.9762856801191548, itae_v: 0.6665965311556841, settle_v: 2.017, settle_all: 2.102, overshoot_alpha: 0.24357040946767572, max_abs_alpha: 0.5, effort: 523.6385124868526, peak_torque: 50.0, chatter_u1: 11703.54361295784, chatter_u2: 7490.65173841889, t_end: 4.0}
