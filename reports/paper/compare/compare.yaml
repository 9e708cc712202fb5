# Controllers compared by twbmr compare: each tuned through the job's stages, cost and budget from the same seeds.
job: "configs/paper.yaml"
controllers: [ftsmc, hsmc]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
metrics:
  cost:
    ftsmc: {median: 54.68123675155903, low_95: 53.77934212401584, high_95: 55.53519059325643}
    hsmc: {median: 60.19759782066408, low_95: 56.529592866837, high_95: 61.65758310437355}
    mann_whitney_u: 1.0
    p: 0.0003108003108003108
    exact: true
  compare.settle_alpha:
    ftsmc: {median: 3.064, low_95: 3.048, high_95: 3.089}
    hsmc: {median: 3.0585, low_95: 3.031, high_95: 3.103}
    mann_whitney_u: 35.0
    p: 0.7984459984459984
    exact: true
  compare.overshoot_alpha:
    ftsmc: {median: 0.5535422279271955, low_95: 0.5423256351476409, high_95: 0.56071311821958}
    hsmc: {median: 0.5955146054057088, low_95: 0.5615932915648776, high_95: 0.6074725146596117}
    mann_whitney_u: 6.0
    p: 0.004662004662004662
    exact: true
  compare.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
  compare_dist.settle_alpha:
    ftsmc: {median: 3.0645000000000002, low_95: 3.047, high_95: 3.091}
    hsmc: {median: 3.0605, low_95: 3.0300000000000002, high_95: 3.107}
    mann_whitney_u: 35.0
    p: 0.7984459984459984
    exact: true
  compare_dist.overshoot_alpha:
    ftsmc: {median: 0.5535623856908812, low_95: 0.5423319153439812, high_95: 0.5606415304488773}
    hsmc: {median: 0.5949968065607697, low_95: 0.5616432782782854, high_95: 0.6078366332006818}
    mann_whitney_u: 6.0
    p: 0.004662004662004662
    exact: true
  compare_dist.settle_all:
    ftsmc: {median: .inf, low_95: .inf, high_95: .inf}
    hsmc: {median: .inf, low_95: .inf, high_95: .inf}
    mann_whitney_u: 32.0
    p: 1.0
    exact: false
