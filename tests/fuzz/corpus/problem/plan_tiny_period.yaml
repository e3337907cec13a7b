kind: plan.joint
robot: puma560
start: [0, 0, 0, 0, 0, 0]
via_points: [[1, 0, 0, 0, 0, 0]]
sampling: {period: 1.0e-12}
