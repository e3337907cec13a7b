kind: underactuated.simulate
robot:
  name: broken_space_robot
  floating_base: {model: planar_free_floating_2link, phi0: 0.5, mass: [40, -4, 3], inertia: [6.667, 0.333, 0.25], length: [1, 1, 1]}
initial: {q: [0, 0, 0]}
duration: 1.0
input: {constant: [0, 0]}
