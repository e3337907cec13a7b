# A project outside trajkit that uses the installed package (tests/install/CMakeLists.txt).
cmake_minimum_required(VERSION 3.22)
project(trajkit_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(trajkit 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE trajkit::dynamics trajkit::io_model)
# As README's "Using trajkit from CMake" advises: export nothing but the MUMPS hook.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(consumer PRIVATE LINKER:--version-script=${trajkit_DIR}/executable_exports.map
                      LINKER:--dynamic-list=${trajkit_DIR}/executable_exports.list)
endif()
