# Controllers compared by twbmr compare: each tuned through the job's stages, cost and budget from the same seeds.
job: "configs/paper.yaml"
controllers: [ftsmc, hsmc]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
metrics:
  cost:
    ftsmc: {median: 55.17475898375789, low_95: 53.98828202884797, high_95: 57.291887812594084}
    hsmc: {median: 56.02923149349857, low_95: 54.913444796543914, high_95: 61.795429039382725}
    mann_whitney_u: 23.0
    p: 0.3822843822843823
    exact: true
  compare.settle_alpha:
    ftsmc: {median: 3.0645, low_95: 3.047, high_95: 3.091}
    hsmc: {median: 3.0595, low_95: 3.044, high_95: 3.072}
    mann_whitney_u: 36.0
    p: 0.7209013209013209
    exact: true
  compare.overshoot_alpha:
    ftsmc: {median: 0.5574580779847387, low_95: 0.5387570545177001, high_95: 0.5792633555679967}
    hsmc: {median: 0.5593476855144222, low_95: 0.5430999954295578, high_95: 0.5816725315040149}
    mann_whitney_u: 31.0
    p: 0.9591297591297592
    exact: true
  compare.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
  compare_dist.settle_alpha:
    ftsmc: {median: 3.065, low_95: 3.047, high_95: 3.093}
    hsmc: {median: 3.0585000000000004, low_95: 3.048, high_95: 3.077}
    mann_whitney_u: 34.0
    p: 0.8747345961020657
    exact: false
  compare_dist.overshoot_alpha:
    ftsmc: {median: 0.5574509448173167, low_95: 0.538793928312775, high_95: 0.5792438584740968}
    hsmc: {median: 0.5593161483280706, low_95: 0.5425058917530792, high_95: 0.5806112957860363}
    mann_whitney_u: 31.0
    p: 0.9591297591297592
    exact: true
  compare_dist.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
