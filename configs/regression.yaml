# Regression records for `twbmr check`; rewritten by `twbmr check --update`.
records:
  - name: start_balance
    job: paper.yaml
    cost: {scenarios: [balance, track], terms: {settle_all: 1, overshoot_alpha: 2, itae_alpha: 0.5}}
    recorded:
      cost: 10.773911273818552
      metrics:
        balance.settle_all: 4.687
        balance.overshoot_alpha: 0.642488439720445
        track.settle_all: 3.741
    tolerance: {rel: 1e-09, abs: 1e-12}
  - name: tuned_paper
    job: paper.yaml
    gains: ../reports/paper/gains.yaml
    cost: {scenarios: [balance, track, robust_dist, robust_payload], terms: {settle_all: 1, overshoot_alpha: 2, itae_alpha: 0.5}}
    recorded:
      cost: 17.35400516655509
      metrics:
        balance.settle_all: 3.261
        balance.overshoot_alpha: 0.5384649131828256
        balance.peak_torque: 2786.995023851925
        track.settle_all: 3.158
        robust_payload.settle_all: 3.124
    tolerance: {rel: 1e-09, abs: 1e-12}
  - name: tuned_hsmc_compare
    job: paper.yaml
    gains: ../reports/paper/gains.yaml
    cost: {scenarios: [compare, compare_hsmc, compare_dist, compare_dist_hsmc], terms: {settle_alpha: 1, settle_e_beta: 1, overshoot_alpha: 1}}
    recorded:
      cost: 20.18382066427943
      metrics:
        compare.settle_alpha: 3.303
        compare_hsmc.settle_alpha: 3.269
        compare.overshoot_alpha: 0.5186611485586341
        compare_hsmc.overshoot_alpha: 0.5191983983967146
    tolerance: {rel: 1e-09, abs: 1e-12}
