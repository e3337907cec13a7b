# exit: 2
# error: trajkit: error: /etc/passwd:1:1: expected a YAML map of keys at the top level, got plain text (not a trajkit problem or robot file?)
kind: kinematics.fk
robot: /etc/passwd
configurations: [[0, 0, 0, 0, 0, 0]]
