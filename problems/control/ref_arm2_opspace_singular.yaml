kind: control.simulate
description: >
  Operational-space free motion through the singular region (6.128): the reference runs
  radially from r = 1.6 m out to r = 2.05 m (beyond the reach l1 + l2 = 2 m) and back. Inside
  D_eps = {|det J| <= 0.2} the task is restricted to the non-singular direction and the
  null-space damping (k_v,stab = 50) moves the arm out along the singular direction, so the
  torques stay bounded; tracking resumes when the reference is back inside.
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.404132, 0.767081]}, {t: 1, p: [1.799044, 0.982822]}, {t: 2, p: [1.404132, 0.767081]}]}
controller: {type: opspace_free, task: [x, y], Kp: 100, Kv: 20, singular_eps: 0.2, kv_stab: 50}
initial: {q: [-0.143492, 1.286996]}
duration: 3
