# Fuzzing of the untrusted-input readers: problem files with every kind's check, robot files,
# CSV files (README, "Reliability"). Two builds of the same harness functions:
#  * TRAJKIT_FUZZ=ON (clang, a build directory of its own): libFuzzer executables fuzz_<name>
#    (the harness and the libraries of TRAJKIT_FUZZ_INSTRUMENT with coverage, ASan and UBSan);
#  * the normal build (and the sanitizer build of .ci/sanitizers): fuzz_replay_<name> replays
#    the kept inputs tests/fuzz/corpus/<name>/ and the seed files as a ctest test (label fuzz).
set(seeds_problem ${PROJECT_SOURCE_DIR}/problems ${PROJECT_SOURCE_DIR}/tests/cli/bad)
set(seeds_robot ${PROJECT_SOURCE_DIR}/data/robots)
set(seeds_csv ${PROJECT_SOURCE_DIR}/data/trajectories ${PROJECT_SOURCE_DIR}/tests/cli/bad/identify_data
    ${PROJECT_SOURCE_DIR}/tests/cli/inputs/binary_trajectory.csv)
foreach(name problem robot csv)
  if(TRAJKIT_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_compile_options(${target} PRIVATE ${TRAJKIT_FUZZ_FLAGS})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${name} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${seeds_${name}})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
  endif()
  # The robot-file parser is in io_model; the problem kinds and the CSV readers need io.
  if(name STREQUAL "robot")
    target_link_libraries(${target} PRIVATE trajkit::io_model)
  else()
    target_link_libraries(${target} PRIVATE trajkit::io)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/libs/io/src)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_compile_definitions(${target} PRIVATE TRAJKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
