# One executable for the kinematics module: every test_*.cpp in this directory (the numeric
# and differential kinematics tests and the analytic-IK tests are dropped in side by side).
file(GLOB kinematics_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT kinematics_test_sources)
  return()
endif()
set(kinematics_test_libs trajkit::kinematics)
if(TARGET trajkit::io_model)
  list(APPEND kinematics_test_libs trajkit::io_model)
endif()
trajkit_add_test(kinematics_tests SOURCES ${kinematics_test_sources} LIBS ${kinematics_test_libs}
                 LABELS kinematics)
if(TARGET trajkit::io_model)
  # Lets the tests also run over the robot catalogue (loadRobot) when the io module exists.
  target_compile_definitions(kinematics_tests PRIVATE TRAJKIT_HAVE_IO_MODEL=1)
endif()
