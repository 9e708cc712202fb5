# Regression records for `twbmr check`; rewritten by `twbmr check --update`.
records:
  - name: start_balance
    job: paper.yaml
    cost: {scenarios: [balance, track], terms: {settle_all: 1, overshoot_alpha: 2, itae_alpha: 0.5}}
    recorded:
      cost: 10.773911273818557
      metrics:
        balance.settle_all: 4.687
        balance.overshoot_alpha: 0.6424884397204451
        track.settle_all: 3.741
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
  - name: tuned_paper
    job: paper.yaml
    gains: ../reports/paper/gains.yaml
    cost: {scenarios: [balance, track, robust_dist, robust_payload], terms: {settle_all: 1, overshoot_alpha: 2, itae_alpha: 0.5}}
    recorded:
      cost: 16.49439695298353
      metrics:
        balance.settle_all: 2.9370000000000003
        balance.overshoot_alpha: 0.6084336115726628
        balance.peak_torque: 3086.258354693268
        track.settle_all: 2.939
        robust_payload.settle_all: 2.919
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
  - name: tuned_hsmc_compare
    job: paper.yaml
    gains: ../reports/paper/gains.yaml
    cost: {scenarios: [compare, compare_hsmc, compare_dist, compare_dist_hsmc], terms: {settle_alpha: 1, settle_e_beta: 1, overshoot_alpha: 1}}
    recorded:
      cost: 20.220892326463158
      metrics:
        compare.settle_alpha: 3.048
        compare_hsmc.settle_alpha: 3.37
        compare.overshoot_alpha: 0.5380687232825216
        compare_hsmc.overshoot_alpha: 0.584895436944397
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
  - name: robot_set_robust
    job: robot.yaml
    gains: ../reports/robot/gains.yaml
    cost: {scenarios: [balance, track, disturbed], samples: 8, aggregate: mean, terms: {settle_all: 1, itae_alpha: 0.5, overshoot_alpha: 1}, requirements: {settle_all: {max: 2.8, weight: 20, probability: 0.95}, chatter_u1_late: {max: 3500, weight: 2, probability: 0.95}, saturation: {max: 0.05, weight: 2, probability: 0.95}}}
    recorded:
      cost: 25.438341431381158
      metrics:
        balance.settle_all: 2.084
        track.settle_all: 2.6
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
