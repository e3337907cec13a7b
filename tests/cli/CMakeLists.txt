# End-to-end tests of the trajkit program: quick commands, exit codes and the exact error
# message of every bad problem file in tests/cli/bad/.
trajkit_add_test(cli_tests SOURCES test_cli.cpp test_bad_inputs.cpp test_reliability.cpp test_ecosystem.cpp test_plots.cpp run_command.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE TRAJKIT_EXE="$<TARGET_FILE:trajkit>")
add_dependencies(cli_tests trajkit)
