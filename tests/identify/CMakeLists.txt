file(GLOB identify_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
trajkit_add_test(identify_tests SOURCES ${identify_test_sources} LIBS trajkit::identify trajkit::io_model
                 LABELS identify)
