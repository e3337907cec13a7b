# trajkit_add_module(<name> [DEPS <targets>...])
#   libs/<name>/src/*.cpp -> static library trajkit_<name> (alias trajkit::<name>),
#   public include directory libs/<name>/include.
function(trajkit_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(trajkit_${name} STATIC ${sources})
  add_library(trajkit::${name} ALIAS trajkit_${name})
  target_include_directories(trajkit_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(trajkit_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(trajkit_${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# trajkit_add_test(<name> SOURCES <files>... [LIBS <targets>...] [LABELS <labels>...])
#   One GoogleTest executable, registered test by test with ctest.
function(trajkit_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    TRAJKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRAJKIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
