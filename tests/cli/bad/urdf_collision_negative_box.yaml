# exit: 2
# error: trajkit: error: tests/cli/bad/../robots/bad_collision_box.urdf:7:64: link 'arm': <box size="0.4 -0.05 0.05">: expected three positive side lengths in m
kind: plan.collision_free
robot: {urdf: ../robots/bad_collision_box.urdf}
scene:
  obstacles:
    - {name: post, type: box, min: [0.5, -0.05, -0.5], max: [0.6, 0.05, 0.5]}
start: {q: [-1]}
goal: {q: [1]}
