# Executables export only TRAJKIT_EXPORTED_SYMBOLS: the MUMPS ordering hook of
# libs/optimize/src/mumps_ordering.cpp, which Ipopt must reach through the dynamic linker, and a
# program's replacements of the global operator new and delete (the allocation-counting tests),
# which must replace them for every library too (else ASan reports malloc vs operator delete).
#
# Why: an executable exports its definitions of every weak symbol that a shared library it links
# also defines, and the dynamic linker then binds the library's calls to the executable's copy.
# For Eigen's inline templates that is an ODR violation across Eigen versions: Debian 12's
# libompl.so.16 was compiled against another Eigen than /usr/include/eigen3, whose
# Product<MatrixXd, DiagonalWrapper> evaluator has a different layout, so InformedRRTstar's
# ompl::ProlateHyperspheroid::updateRotation ran trajkit's instantiation on its own data and
# crashed (SIGSEGV on every solve; test Plan.PillarsWithTheOptimizingRrtsP1).
#
# Two linker inputs: a version script (executable_exports.map) makes everything else local, and a
# dynamic list (executable_exports.list) makes ld export the listed symbols, which it would not
# do for an executable under the script alone. Their names carry a hash of the list, so a change
# of the list changes every link command and relinks every executable.
#
# GCC only: clang's sanitizer runtimes are linked statically and must export their interceptors
# (the TRAJKIT_FUZZ build), which `local: *` would hide; GCC's sanitizers are shared libraries.
set(TRAJKIT_EXPORTED_SYMBOLS dmumps_c _Znw* _Zna* _Zdl* _Zda*)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(JOIN TRAJKIT_EXPORTED_SYMBOLS "; " symbols)
  string(MD5 hash "${symbols}")
  set(TRAJKIT_EXPORTS_MAP ${PROJECT_BINARY_DIR}/executable_exports-${hash}.map)
  set(TRAJKIT_EXPORTS_LIST ${PROJECT_BINARY_DIR}/executable_exports-${hash}.list)
  file(WRITE ${TRAJKIT_EXPORTS_MAP} "{\n  global: ${symbols};\n  local: *;\n};\n")
  file(WRITE ${TRAJKIT_EXPORTS_LIST} "{\n  ${symbols};\n};\n")
  add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--version-script=${TRAJKIT_EXPORTS_MAP}>"
                   "$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--dynamic-list=${TRAJKIT_EXPORTS_LIST}>")
endif()
