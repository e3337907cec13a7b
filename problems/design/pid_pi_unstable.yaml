name: pid_pi_unstable
description: >
  A PI realisation whose residual spectrum is unstable (a result, stable: false): the REF-D5c
  plant, K_1 placing {-1, -2, -3, -4} on x_1 = [integral of y; x], keeping {-1, -2} leaves the
  roots of s^2 - s + 2 = 0.5 +- j sqrt(7)/2. pid_generalised_fixes_pi.yaml repairs it.
kind: design.pid
structure: pi
system:
  A: [[0, 1, 0], [0, 0, 1], [2, -1, -2]]
  B: [[0], [0], [1]]
  C: [[1, 0, 0]]
poles: [-1, -2, -3, -4]
keep: [-1, -2]
