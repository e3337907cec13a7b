# exit: 2
# error: trajkit: error: tests/cli/bad/topp_torque_without_robot.yaml:5:9: key 'limits': torque limits need a 'robot'
kind: optimize.path_timing
path: {type: line, from: [0, 0], to: [1, 1]}
limits: {tau_max: [10, 10]}
