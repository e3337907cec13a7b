# One executable for the planning module; plan1 (blends, joint space) and plan2 (Cartesian)
# both drop their test_*.cpp files here.
file(GLOB planning_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(planning_test_sources)
  trajkit_add_test(planning_tests SOURCES ${planning_test_sources}
    LIBS trajkit::planning trajkit::io_model LABELS planning)
endif()
