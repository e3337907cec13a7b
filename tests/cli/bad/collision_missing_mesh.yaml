# exit: 2
# error: trajkit: error: tests/cli/bad/collision_missing_mesh.yaml:7:41: key 'scene.obstacles[0].file': mesh file 'tests/cli/bad/meshes/no_such_fixture.stl' does not exist
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: fixture, type: mesh, file: meshes/no_such_fixture.stl}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
