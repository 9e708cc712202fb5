# The paper's claims (Nguyen et al., Section 4) that
# `twbmr report configs/paper.yaml --claims configs/paper_claims.yaml`
# holds a set's runs against; the keys are in io/claims_file.h.
claims:
  - claim: "balance: x, v, alpha in their bands by"
    paper: about 3 s
    scenario: balance
    latest_of: [settle_e_x, settle_v, settle_alpha]
    at_most: 3.0
    unit: s
  - claim: "balance: alpha overshoot"
    paper: about 0.4 rad
    scenario: balance
    latest_of: [overshoot_alpha]
    at_most: 0.4
    unit: rad
  - claim: "track: e_x, e_y in their bands by"
    paper: about 3 s
    scenario: track
    latest_of: [settle_e_x, settle_e_y]
    at_most: 3.0
    unit: s
  - {claim: "robust_dist: stays up and settles", paper: stable, scenario: robust_dist, settles: true}
  - {claim: "robust_payload: stays up and settles", paper: stable, scenario: robust_payload, settles: true}
  # FTSMC against HSMC as a study (twbmr compare, scripts/paper.sh): each
  # controller tuned through the same stages, cost and budget from the same
  # 8 seeds, then run in the compare scenario. A claim is met when FTSMC's
  # median is lower and the Mann-Whitney test tells the two apart (p < 0.05).
  - claim: "compare: FTSMC settles alpha faster than HSMC"
    paper: faster
    study: ../reports/paper/compare/compare.yaml
    metric: compare.settle_alpha
    controller: ftsmc
    versus: hsmc
    unit: s
  - claim: "compare: FTSMC overshoots less than HSMC"
    paper: less
    study: ../reports/paper/compare/compare.yaml
    metric: compare.overshoot_alpha
    controller: ftsmc
    versus: hsmc
    unit: rad
    digits: 4
  - claim: "compare (disturbed): FTSMC settles alpha faster than HSMC"
    paper: faster
    study: ../reports/paper/compare/compare.yaml
    metric: compare_dist.settle_alpha
    controller: ftsmc
    versus: hsmc
    unit: s
# Balancing from the paper's tilt by about 3 s with about 0.4 rad of
# overshoot: a set that misses it gets the analysis of why.
limit: {scenario: balance, settle: 3.0, overshoot: 0.4}
