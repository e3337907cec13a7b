# trajkit_add_module(<name> [DEPS <targets>...])
#   libs/<name>/src/*.cpp -> static library trajkit_<name> (alias trajkit::<name>),
#   public include directory libs/<name>/include.
function(trajkit_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(trajkit_${name} STATIC ${sources})
  add_library(trajkit::${name} ALIAS trajkit_${name})
  target_include_directories(trajkit_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(trajkit_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(trajkit_${name} PRIVATE -Wall -Wextra -Wpedantic)
  trajkit_install_library(trajkit_${name} ${name} ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

# trajkit_install_library(<target> <export name> [<include dir>])
#   Installs a library into the trajkitTargets export set as trajkit::<export name>, with the
#   public headers of <include dir> (cmake --install; see cmake/TrajkitInstall.cmake).
function(trajkit_install_library target export_name)
  include(GNUInstallDirs)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT trajkitTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(ARGC GREATER 2)
    install(DIRECTORY ${ARGV2}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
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
