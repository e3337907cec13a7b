kind: control.simulate
description: >
  Payload mismatch, Slotine-Li (7.38)-(7.39): the same plant and nominal model as
  ref_arm2_payload_computed_torque, with the estimate adapted on line from the standard
  parameters of the nominal arm; the tracking error is far smaller than with computed torque.
robot: ref_arm2_payload
model_estimate: {robot: ref_arm2}
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: slotine_li_joint, Lambda: 10, KD: 20, Gamma: 0.2}
