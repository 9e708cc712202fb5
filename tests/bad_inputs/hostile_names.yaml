# Scenario and stage names an attacker would write: gnuplot and shell syntax,
# a path that climbs out of the output folder, a line break.
gains: {kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}
controller: {boundary_layer: 0.02}
scenarios:
  - {name: "e'; system('touch PWNED'); print '", duration: 0.3, initial: {alpha: 0.2}}
  - {name: "../../ESCAPED", duration: 0.3, initial: {alpha: 0.2}}
  - {name: "`touch PWNED`$(touch PWNED)", duration: 0.3, initial: {alpha: 0.2}}
  - {name: "line\nbreak'; system('touch PWNED'); print '", duration: 0.3, initial: {alpha: 0.2}}
uncertainty:
  samples: 2
  parameters:
    c: {relative: {std: 0.1}}
robustness:
  scenarios: ["e'; system('touch PWNED'); print '", "../../ESCAPED"]
  requirements: {settle_all: {max: 5, probability: 0.5}}
