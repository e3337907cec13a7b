# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_huge_duration.yaml:6:11: key 'duration': the simulation would need 1e+09 RK4 steps (steps, default duration / 1 ms); the limit is 1e+08 (shorten 'duration' or give fewer 'steps')
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 1.0e6
input: {constant: [0, 0]}
