# Controllers compared by twbmr compare: each tuned through the job's stages, cost and budget from the same seeds.
job: "configs/paper.yaml"
controllers: [ftsmc, hsmc]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
metrics:
  cost:
    ftsmc: {median: 54.28066846133984, low_95: 53.55444818175542, high_95: 55.16552136843991}
    hsmc: {median: 54.882578535270056, low_95: 53.8834198627246, high_95: 56.29839392632013}
    mann_whitney_u: 19.0
    p: 0.19487179487179487
    exact: true
  compare.settle_alpha:
    ftsmc: {median: 3.024, low_95: 3.0060000000000002, high_95: 3.068}
    hsmc: {median: 3.0285, low_95: 3.017, high_95: 3.097}
    mann_whitney_u: 25.0
    p: 0.5053613053613054
    exact: true
  compare.overshoot_alpha:
    ftsmc: {median: 0.5447489459557739, low_95: 0.5365640840095203, high_95: 0.5625840124518465}
    hsmc: {median: 0.5705283436920845, low_95: 0.5481696247799075, high_95: 0.5762310610112484}
    mann_whitney_u: 13.0
    p: 0.049883449883449886
    exact: true
  compare.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
  compare_dist.settle_alpha:
    ftsmc: {median: 3.023, low_95: 3.001, high_95: 3.0685000000000002}
    hsmc: {median: 3.027, low_95: 3.016, high_95: 3.099}
    mann_whitney_u: 25.0
    p: 0.5053613053613054
    exact: true
  compare_dist.overshoot_alpha:
    ftsmc: {median: 0.5447804954411546, low_95: 0.5365925428553411, high_95: 0.5625795156440921}
    hsmc: {median: 0.5705469265652268, low_95: 0.5482251326498201, high_95: 0.5762337169091786}
    mann_whitney_u: 13.0
    p: 0.049883449883449886
    exact: true
  compare_dist.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
