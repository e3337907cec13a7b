# Every dependency the toolkit uses is found here, in one place, so that a missing
# Debian package fails the configure step rather than a later build.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Ceres REQUIRED)
find_package(fcl REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()
if(TRAJKIT_BENCH)
  find_package(benchmark REQUIRED)
  find_package(orocos_kdl REQUIRED)
endif()

# OMPL 1.5 on Debian exports variables rather than a target; wrap them in one.
if(NOT TARGET trajkit_ompl)
  add_library(trajkit_ompl INTERFACE)
  target_include_directories(trajkit_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(trajkit_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization
                        Boost::filesystem Boost::system)
endif()
# Orocos KDL exports include dirs and libraries as variables as well.
if(TRAJKIT_BENCH AND NOT TARGET trajkit_kdl)
  add_library(trajkit_kdl INTERFACE)
  target_include_directories(trajkit_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(trajkit_kdl INTERFACE ${orocos_kdl_LIBRARIES})
endif()
