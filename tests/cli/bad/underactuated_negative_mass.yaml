# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_negative_mass.yaml:6:71: key 'robot.floating_base.mass': expected positive values (m0 (base), m1, m2 in kg), got -4.000000 at position 2
kind: underactuated.simulate
robot:
  name: broken_space_robot
  floating_base: {model: planar_free_floating_2link, phi0: 0.5, mass: [40, -4, 3], inertia: [6.667, 0.333, 0.25], length: [1, 1, 1]}
initial: {q: [0, 0, 0]}
duration: 1.0
input: {constant: [0, 0]}
