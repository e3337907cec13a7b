# Executables export no symbols of their own but the MUMPS hook and replacements of the global
# operator new/delete (cmake/executable_exports.map).
#
# Why: an executable exports its definitions of every weak symbol that a shared library it links
# also defines, and the dynamic linker then binds the library's calls to the executable's copy.
# For Eigen's inline templates that is an ODR violation across Eigen versions: Debian 12's
# libompl.so.16 was compiled against another Eigen than /usr/include/eigen3, whose
# Product<MatrixXd, DiagonalWrapper> evaluator has a different layout, so InformedRRTstar's
# ompl::ProlateHyperspheroid::updateRotation ran trajkit's instantiation on its own data and
# crashed (SIGSEGV on every solve; tests/collision/test_planners.cpp InformedRRTstar).
#
# GCC only: clang's sanitizer runtimes are linked statically and must export their interceptors
# (the TRAJKIT_FUZZ build), which `local: *` would hide; GCC's sanitizers are shared libraries.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--version-script=${CMAKE_CURRENT_LIST_DIR}/executable_exports.map>")
endif()
