# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_input_matrix_2x2.yaml:11:19: key 'robot.floating_base.input_matrix': the input matrix H must be 3x2 (3 coordinates q0, q1, q2 by 2 joint torques, spec/60 §1.5); got 2x2
kind: underactuated.simulate
robot:
  name: paper_h
  floating_base:
    model: planar_free_floating_2link
    mass: [40, 4, 3]
    inertia: [6.667, 0.333, 0.25]
    length: [1, 1, 1]
    input_matrix: [[1, 0], [0, 1]]     # (3.17) as printed: dimensionally impossible
initial: {q: [0, 0, 0]}
duration: 1.0
input: {constant: [0, 0]}
