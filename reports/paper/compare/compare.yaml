# Controllers compared by twbmr compare: each tuned through the job's stages, cost and budget from the same seeds.
job: "configs/paper.yaml"
controllers: [ftsmc, hsmc]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
metrics:
  cost:
    ftsmc: {median: 55.794233422254685, low_95: 54.62369164438183, high_95: 56.65840232876595}
    hsmc: {median: 54.78128627057951, low_95: 53.71234323995758, high_95: 61.01534186244729}
    mann_whitney_u: 35.0
    p: 0.7984459984459984
    exact: true
  compare.settle_alpha:
    ftsmc: {median: 3.0570000000000004, low_95: 3.0020000000000002, high_95: 3.1035000000000004}
    hsmc: {median: 3.04, low_95: 3.028, high_95: 3.096}
    mann_whitney_u: 35.0
    p: 0.792746526993248
    exact: false
  compare.overshoot_alpha:
    ftsmc: {median: 0.5571651827232745, low_95: 0.5478946333425148, high_95: 0.56687881149692}
    hsmc: {median: 0.550768555200312, low_95: 0.5424298932966318, high_95: 0.5825967788283963}
    mann_whitney_u: 38.0
    p: 0.5737373737373738
    exact: true
  compare.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
  compare_dist.settle_alpha:
    ftsmc: {median: 3.0570000000000004, low_95: 3.001, high_95: 3.1055}
    hsmc: {median: 3.0395000000000003, low_95: 3.027, high_95: 3.099}
    mann_whitney_u: 35.0
    p: 0.7984459984459984
    exact: true
  compare_dist.overshoot_alpha:
    ftsmc: {median: 0.5571727861372606, low_95: 0.5479150627244216, high_95: 0.5669088988489699}
    hsmc: {median: 0.5507462332807223, low_95: 0.5424179018851583, high_95: 0.5826708996877318}
    mann_whitney_u: 38.0
    p: 0.5737373737373738
    exact: true
  compare_dist.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
