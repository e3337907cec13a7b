# One executable for the control module (design, LQ/Kalman, linearisation tests).
file(GLOB control_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(control_test_libs trajkit::control)
# Tests that linearise catalogue robots read them through io_model.
if(TARGET trajkit::io_model)
  list(APPEND control_test_libs trajkit::io_model)
endif()
trajkit_add_test(control_tests SOURCES ${control_test_sources} LIBS ${control_test_libs}
                 LABELS control)
