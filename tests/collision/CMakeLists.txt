file(GLOB collision_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(collision_tests SOURCES ${collision_test_sources} LIBS trajkit::collision trajkit::io_model fcl
                 trajkit_ompl LABELS collision)
# The test-facing internals of libs/collision (world_internals.hpp, planner_injection.hpp; §S10 G9, P10).
target_include_directories(collision_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/collision/src)
