# Randomised property tests at scale (≥ 10⁴ random problems per solver; README, "Reliability").
# Not part of CI: the target is not built by default nor registered with ctest. Run with
#   cmake --build build --target stress_tests && build/tests/stress/stress_tests
add_executable(stress_tests EXCLUDE_FROM_ALL test_stress.cpp)
target_link_libraries(stress_tests PRIVATE trajkit::io GTest::gtest GTest::gtest_main)
target_include_directories(stress_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(stress_tests PRIVATE -Wall -Wextra)
