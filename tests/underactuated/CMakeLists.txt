file(GLOB underactuated_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(underactuated_tests SOURCES ${underactuated_test_sources} LIBS trajkit::underactuated
                 LABELS underactuated)
