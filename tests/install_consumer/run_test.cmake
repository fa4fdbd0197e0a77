# SPDX-License-Identifier: MIT
# ctest: install the build tree into a fresh prefix, build the consumer project against the
# package and run it. -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
foreach(f lib/libfdisim_smac_fdi.a lib/cmake/fdisim/fdisimConfig.cmake
    lib/cmake/fdisim/fdisimConfigVersion.cmake include/fdisim/model/aircraft_model.h
    include/fdisim/fdisim_msgs.h include/fdisim/runtime/component.h
    share/fdisim/idl/fdisim_run_control.idl)
  if(NOT EXISTS ${WORK_DIR}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install_consumer -B ${WORK_DIR}/build
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
step(${WORK_DIR}/build/consumer ${SOURCE_DIR}/deploy/aircraft/smac-fdi.yaml)
message(STATUS "consumer: ${last_output}")
if(NOT last_output MATCHES "residual_p_radps 0\\.1")
  message(FATAL_ERROR "unexpected consumer output: ${last_output}")
endif()
