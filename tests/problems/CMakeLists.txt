# Regression over problems/: every reference problem is solved and its result.json compared
# with the golden summary tests/golden/<area>/<name>.json.
trajkit_add_test(problem_tests SOURCES test_problems.cpp json_compare.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(problem_tests PRIVATE TRAJKIT_EXE="$<TARGET_FILE:trajkit>")
target_sources(problem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/run_command.cpp)
target_include_directories(problem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
add_dependencies(problem_tests trajkit)
# The tests are discovered by running problem_tests after it links, so a new problem file must
# relink it: the list of problems/ (re-globbed on every build) is a dependency of its object.
file(GLOB_RECURSE reference_problem_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/problems/*.yaml)
string(JOIN "\n" reference_problem_list ${reference_problem_files})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/reference_problems.txt CONTENT "${reference_problem_list}\n")
set_source_files_properties(test_problems.cpp PROPERTIES OBJECT_DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/reference_problems.txt)
