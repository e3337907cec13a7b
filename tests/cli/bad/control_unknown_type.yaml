# exit: 2
# error: trajkit: error: tests/cli/bad/control_unknown_type.yaml:6:20: key 'controller.type': unknown controller type 'pid_controller'; expected one of: decentralized_servo, computed_torque, joint_pid, sliding_siso, sliding_robot, perturbation_lq, slotine_li_joint, mrac, rmac, slotine_li_cartesian, slotine_li_constrained, stiffness, impedance, hybrid, opspace_free, opspace_constrained, opspace_redundant
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: pid_controller, KP: 100, KD: 20}
duration: 1
