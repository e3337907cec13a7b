# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_both_inputs.yaml:8:3: key 'input': expected exactly one of 'pd_gravity' or 'torque'
kind: dynamics.simulate
robot: planar2r
initial: {q: [0, 0]}
duration: 1.0
input:
  torque: {constant: [0, 0]}
  pd_gravity: {setpoint: [0, 0], kp: [10, 10], kd: [1, 1]}
