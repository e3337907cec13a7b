kind: control.simulate
description: >
  Payload mismatch, MRAC of Nicosia and Tomei (7.9)-(7.20), case (ii): the plant and nominal model
  of ref_arm2_payload_computed_torque; the gains P_u = k_u I, k_d1 and k_d3 follow the sufficient
  bounds (7.16) x 1.2 computed on the nominal model along the reference path. The unit-vector law
  is a relay in effect, so it is sampled at 10 kHz, as T-27 is, with the sampled layer delta_min
  (delta omitted; with delta = 1e-5 both torques chatter +-314 N m every sample); the integral
  term k_i of (7.17) holds gravity inside that layer.
robot: ref_arm2_payload
model_estimate: {robot: ref_arm2}
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
control_period: 1.0e-4
controller: {type: mrac, k_i: 5000}
