# exit: 2
# error: trajkit: error: tests/cli/bad/unknown_kind.yaml:3:7: key 'kind': unknown problem kind 'kinematics.fwd' (did you mean 'kinematics.fk'? `trajkit kinds` lists them all)
kind: kinematics.fwd
robot: puma560
