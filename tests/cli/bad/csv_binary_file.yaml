# exit: 2
# error: trajkit: error: tests/cli/bad/csv_binary_file.yaml:5:19: key 'trajectory.csv': in tests/cli/bad/../inputs/binary_trajectory.csv:3: not a CSV file: it contains control bytes (a binary file?)
kind: dynamics.inverse
robot: puma560
trajectory: {csv: ../inputs/binary_trajectory.csv}
