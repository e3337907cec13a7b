# exit: 1
# error: trajkit: numerical failure: steady-state Kalman filter (dual DARE for (Aᵀ, Cᵀ); uncontrollable ⇔ undetectable from C): DARE: no stabilising solution: (A,B) is not stabilisable: mode(s) {1.2} of A − BR⁻¹Nᵀ with |λ| ≥ 1 are uncontrollable
kind: design.kalman
system: {A: {diag: [1.2, 0.5]}, C: [[0, 1]], dt: 0.1}
noise: {Qn: {diag: [1, 1]}, Rn: 1}
