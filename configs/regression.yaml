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
      cost: 16.303110185188867
      metrics:
        balance.settle_all: 2.95
        balance.overshoot_alpha: 0.6141635823399016
        balance.peak_torque: 3048.172530535231
        track.settle_all: 2.949
        robust_payload.settle_all: 2.942
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
  - name: tuned_hsmc_compare
    job: paper.yaml
    gains: ../reports/paper/gains.yaml
    cost: {scenarios: [compare, compare_hsmc, compare_dist, compare_dist_hsmc], terms: {settle_alpha: 1, settle_e_beta: 1, overshoot_alpha: 1}}
    recorded:
      cost: 18.840534503859228
      metrics:
        compare.settle_alpha: 3.082
        compare_hsmc.settle_alpha: 2.662
        compare.overshoot_alpha: 0.5432248495047354
        compare_hsmc.overshoot_alpha: 0.5805234388750045
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
  - name: robot_set_robust
    job: robot.yaml
    gains: ../reports/robot/gains.yaml
    cost: {scenarios: [balance, track, disturbed], samples: 8, aggregate: mean, terms: {settle_all: 1, itae_alpha: 0.5, overshoot_alpha: 1}, requirements: {settle_all: {max: 2.8, weight: 20, probability: 0.95}, chatter_u1_late: {max: 3500, weight: 2, probability: 0.95}, saturation: {max: 0.05, weight: 2, probability: 0.95}}}
    recorded:
      cost: 24.15016976210363
      metrics:
        balance.settle_all: 2.166
        track.settle_all: 2.603
    tolerance: {rel: 1.0e-09, abs: 1.0e-12}
