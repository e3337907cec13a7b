trajkit_add_module(dynamics DEPS trajkit::kinematics Ceres::ceres)
# The explicit instantiations are the longest compiles of the tree: with CMAKE_UNITY_BUILD they
# stay translation units of their own, so that they build in parallel (detail/instantiate.hpp).
file(GLOB instantiations ${CMAKE_CURRENT_SOURCE_DIR}/src/instantiate_*.cpp)
set_source_files_properties(${instantiations} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
