# Awkward values: a subnormal, the smallest normal, 1/3, 0.1 + 0.2, one ulp
# above 1, a huge and a tiny one, and numbers a YAML 1.1 reader mistakes for
# strings when written as 1e-05.
gains: {kx: 1.0e-05, kbeta: 0.30000000000000004, c1: 0.3333333333333333, c2: 5.0e-324, c3: 2.2250738585072014e-308,
        c4: 1.0000000000000002, c5: 1.0e+300, k1: 123456789.12345679, k2: 0.0, k3: 7.0, k4: 1.0e-07, gamma: 0.138,
        zeta: 0.14}
controller: {boundary_layer: 0.0625, eps: 1.0e-06, lowpass: {alpha_dot: 35.5, v: 12.25, beta_dot: 100.0}}
plant: {m_p: 30.055705474697223, c: 0.9001655655496744}
cost: 1.25
