kind: control.simulate
description: >
  Payload mismatch, computed torque: the arm carries a 0.5 kg payload at the tip
  (ref_arm2_payload) but the controller's model is the nominal REF-ARM2, so the decoupling
  (5.95)-(5.96) leaves a tracking error. Compare ref_arm2_payload_slotine_li, which adapts.
robot: ref_arm2_payload
model_estimate: {robot: ref_arm2}
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: computed_torque, KP: 100, KD: 20}
