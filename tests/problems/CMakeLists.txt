# Regression over problems/: every reference problem is solved and its result.json compared
# with the golden summary tests/golden/<area>/<name>.json.
trajkit_add_test(problem_tests SOURCES test_problems.cpp json_compare.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(problem_tests PRIVATE TRAJKIT_EXE="$<TARGET_FILE:trajkit>")
target_sources(problem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/run_command.cpp)
target_include_directories(problem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
add_dependencies(problem_tests trajkit)
