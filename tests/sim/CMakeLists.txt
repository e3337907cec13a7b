file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(sim_tests SOURCES ${sim_test_sources} LIBS trajkit::sim trajkit::io_model
                 LABELS sim)
# T-31: a separate binary, because it interposes malloc to count the controllers' allocations (not
# in a sanitizer build, whose allocator the interposed malloc would replace).
if(NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_DEBUG}" MATCHES "sanitize=address")
  trajkit_add_test(sim_controller_no_allocation SOURCES no_allocation_controllers.cpp LIBS trajkit::sim trajkit::io_model
                   LABELS sim)
endif()
