# cmake -P script of the install.consumer test (see CMakeLists.txt).
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f lib/cmake/trajkit/trajkitConfig.cmake lib/cmake/trajkit/trajkitConfigVersion.cmake bin/trajkit
          include/trajkit/dynamics/rnea.hpp include/trajkit/io/urdf.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Public headers include nothing private: no installed header names a src/ directory.
file(GLOB_RECURSE headers ${prefix}/include/*.hpp ${prefix}/include/*.hxx)
foreach(h IN LISTS headers)
  file(STRINGS ${h} private REGEX "#include \"(src/|\\.\\./)|#include <(urdf|tinyxml|Ipopt|coin|ompl|fcl)")
  if(private)
    message(FATAL_ERROR "${h} includes a private or solver header: ${private}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${SOURCE_DIR}/data/urdf/puma560.urdf)
message(STATUS "${last_output}")
run(${prefix}/bin/trajkit --version)
file(REMOVE_RECURSE ${WORK_DIR})
