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

# TRAJKIT_FUZZ: the libFuzzer harnesses of tests/fuzz (clang only, a build directory of its own;
# README, "Reliability"). The libraries of TRAJKIT_FUZZ_INSTRUMENT -- by default core, model and
# both io libraries: the YAML layer, the robot-file and CSV readers and every kind's parse and
# check -- and the harnesses are compiled with coverage feedback (fuzzer-no-link), ASan and
# UBSan; the solver modules underneath are plain clang code (a faster build). ALL
# instruments every library.
option(TRAJKIT_FUZZ "Build the libFuzzer harnesses fuzz_<name> of tests/fuzz (clang)" OFF)
set(TRAJKIT_FUZZ_INSTRUMENT "core;model;io_model;io" CACHE STRING
    "TRAJKIT_FUZZ: the libraries (trajkit_<name>) built with coverage, ASan and UBSan, or ALL")
set(TRAJKIT_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
if(TRAJKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRAJKIT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  if(TRAJKIT_FUZZ_INSTRUMENT STREQUAL "ALL")
    add_compile_options(${TRAJKIT_FUZZ_FLAGS})
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

# TRAJKIT_TSAN: ThreadSanitizer (spec/80 §S10 P14: OMPL's PRM* checks states from two threads),
# a build directory of its own; .ci/tsan builds only what collision_tests needs and runs P14.
option(TRAJKIT_TSAN "Build with ThreadSanitizer (.ci/tsan)" OFF)
if(TRAJKIT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TrajkitDependencies)
include(TrajkitHelpers)
include(TrajkitExports)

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

if(TRAJKIT_FUZZ AND NOT TRAJKIT_FUZZ_INSTRUMENT STREQUAL "ALL")
  foreach(name IN LISTS TRAJKIT_FUZZ_INSTRUMENT)
    target_compile_options(trajkit_${name} PRIVATE ${TRAJKIT_FUZZ_FLAGS})
  endforeach()
endif()

include(TrajkitInstall)  # cmake --install: libraries, headers, trajkit, trajkitConfig.cmake

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TRAJKIT_BENCH)
  add_subdirectory(bench)
endif()
