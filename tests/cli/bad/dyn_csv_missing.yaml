# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_csv_missing.yaml:5:19: key 'trajectory.csv': in tests/cli/bad/no_such_file.csv: cannot read the CSV file (does it exist?)
kind: dynamics.inverse
robot: puma560
trajectory: {csv: no_such_file.csv}
