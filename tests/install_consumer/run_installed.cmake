# SPDX-License-Identifier: MIT
# ctest: install the build tree into a fresh prefix and run the installed executables on the
# installed scenarios: `fdisim run` must give the build tree's fingerprint, and `fdisim launch`
# (which finds the member executables next to itself) the same one again.
# -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()
# The fingerprint printed by a run (in-process: "fingerprint X"; launched: the coordinator's line).
function(fingerprint_of text var)
  if(NOT text MATCHES "fingerprint ([0-9a-f]+)")
    message(FATAL_ERROR "no fingerprint in:\n${text}")
  endif()
  set(${var} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/fdisim bin/fdisim-plant bin/fdisim-sensors bin/fdisim-autopilot bin/fdisim-recorder
    bin/fdisim-coordinator share/fdisim/scenarios/straight-and-level.yaml
    share/fdisim/aircraft/smac-fdi.yaml share/fdisim/campaigns/all-schemes.yaml
    share/fdisim/sfdi/weights.txt)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

set(scenario emmae-aileron2-lock.yaml)  # 10 s, a diagnoser, redundant sensors: short and rich
step(${BUILD_DIR}/bin/fdisim run ${SOURCE_DIR}/deploy/scenarios/${scenario}
  --out ${WORK_DIR}/build-run)
fingerprint_of("${last_output}" expected)
step(${prefix}/bin/fdisim run ${prefix}/share/fdisim/scenarios/${scenario} --out ${WORK_DIR}/run)
fingerprint_of("${last_output}" installed_run)
step(${prefix}/bin/fdisim launch ${prefix}/share/fdisim/scenarios/${scenario}
  --out ${WORK_DIR}/launch)
fingerprint_of("${last_output}" installed_launch)
message(STATUS "fingerprints: build ${expected}, installed run ${installed_run}, launch ${installed_launch}")
if(NOT installed_run STREQUAL expected OR NOT installed_launch STREQUAL expected)
  message(FATAL_ERROR "fingerprints differ: build ${expected}, installed run ${installed_run}, "
    "installed launch ${installed_launch}")
endif()
# `fdisim bench` without a scenario finds the installed default scenario, not the source tree's.
step(${prefix}/bin/fdisim bench --repeat 1)
string(FIND "${last_output}" "(${prefix}/share/fdisim/scenarios/straight-and-level.yaml)" at)
if(at EQUAL -1)
  message(FATAL_ERROR "bench did not run the default scenario:\n${last_output}")
endif()
