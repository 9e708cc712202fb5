# Controllers compared by twbmr compare: each tuned through the job's stages, cost and budget from the same seeds.
job: "configs/paper.yaml"
controllers: [ftsmc, hsmc]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
metrics:
  cost:
    ftsmc: {median: 56.202854791082984, low_95: 55.14148559774842, high_95: 61.13396951237163}
    hsmc: {median: 61.20082995252427, low_95: 56.49386540243814, high_95: 62.12837204231599}
    mann_whitney_u: 17.0
    p: 0.1303807303807304
    exact: true
  compare.settle_alpha:
    ftsmc: {median: 3.0789999999999997, low_95: 3.034, high_95: 3.09}
    hsmc: {median: 3.0520000000000005, low_95: 2.988, high_95: 3.061}
    mann_whitney_u: 47.0
    p: 0.1303807303807304
    exact: true
  compare.overshoot_alpha:
    ftsmc: {median: 0.5752053167869138, low_95: 0.542990355619615, high_95: 0.602113549646187}
    hsmc: {median: 0.5874113331081514, low_95: 0.56121322860229, high_95: 0.6113070331250913}
    mann_whitney_u: 22.0
    p: 0.3282051282051282
    exact: true
  compare.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
  compare_dist.settle_alpha:
    ftsmc: {median: 3.0815, low_95: 3.0275, high_95: 3.093}
    hsmc: {median: 3.0495, low_95: 2.988, high_95: 3.061}
    mann_whitney_u: 47.0
    p: 0.1303807303807304
    exact: true
  compare_dist.overshoot_alpha:
    ftsmc: {median: 0.575249017371465, low_95: 0.542989380355911, high_95: 0.6021180987501986}
    hsmc: {median: 0.5874871827011385, low_95: 0.5612974148170667, high_95: 0.611255209526755}
    mann_whitney_u: 22.0
    p: 0.3282051282051282
    exact: true
  compare_dist.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
