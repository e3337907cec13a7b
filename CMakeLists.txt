cmake_minimum_required(VERSION 3.22)
project(trajkit VERSION 0.1.0 LANGUAGES CXX)

# C++20, Release by default: trajkit is a numerical toolkit, debug builds are opt-in.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_TESTING "Build the tests" ON)
option(TRAJKIT_BENCH "Build the benchmarks in bench/ (needs Google Benchmark and Orocos KDL)" ON)

# TRAJKIT_FUZZ: the libFuzzer harnesses of tests/fuzz (clang only, a build directory of its own:
# every library is instrumented for coverage, ASan and UBSan; README, "Reliability").
option(TRAJKIT_FUZZ "Build the libFuzzer harnesses fuzz_<name> of tests/fuzz (clang)" OFF)
if(TRAJKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRAJKIT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TrajkitDependencies)
include(TrajkitHelpers)

# Modules in dependency order (DESIGN.md). Each one is libs/<module>/.
set(TRAJKIT_MODULES core model kinematics dynamics planning control sim optimize collision
    identify underactuated io)
# TRAJKIT_ONLY: a subset of modules to build (with their tests), for working on one module
# while others are in flux; empty builds everything.
set(TRAJKIT_ONLY "" CACHE STRING "Build only these modules (semicolon list); empty: all")
set(TRAJKIT_ENABLED_MODULES "")
foreach(module IN LISTS TRAJKIT_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/libs/${module}/CMakeLists.txt AND
     (NOT TRAJKIT_ONLY OR module IN_LIST TRAJKIT_ONLY))
    add_subdirectory(libs/${module})
    list(APPEND TRAJKIT_ENABLED_MODULES ${module})
  endif()
endforeach()

if(TARGET trajkit_io)
  add_subdirectory(apps/trajkit)
endif()

include(TrajkitInstall)  # cmake --install: libraries, headers, trajkit, trajkitConfig.cmake

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TRAJKIT_BENCH)
  add_subdirectory(bench)
endif()
