file(GLOB collision_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(collision_tests SOURCES ${collision_test_sources} LIBS trajkit::collision trajkit::io_model fcl
                 LABELS collision)
