file(GLOB optimize_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(optimize_tests SOURCES ${optimize_test_sources} LIBS trajkit::optimize trajkit::io_model LABELS optimize)
# test_mumps_ordering.cpp checks the MUMPS hook of libs/optimize/src/mumps_ordering.hpp.
target_include_directories(optimize_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/optimize/src)
