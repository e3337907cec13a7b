file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(sim_tests SOURCES ${sim_test_sources} LIBS trajkit::sim trajkit::io_model
                 LABELS sim)
