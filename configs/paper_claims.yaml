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
  - claim: "compare: FTSMC settles alpha faster than HSMC"
    paper: faster
    scenario: compare
    below: compare_hsmc
    metric: settle_alpha
    unit: s
  - claim: "compare: FTSMC overshoots less than HSMC"
    paper: less
    scenario: compare
    below: compare_hsmc
    metric: overshoot_alpha
    unit: rad
    digits: 4
# Balancing from the paper's tilt by about 3 s with about 0.4 rad of
# overshoot: a set that misses it gets the analysis of why.
limit: {scenario: balance, settle: 3.0, overshoot: 0.4}
