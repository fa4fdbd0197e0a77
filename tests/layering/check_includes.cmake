# SPDX-License-Identifier: MIT
# The layering rules of docs/ARCHITECTURE.md, checked on the sources' #include lines:
#   cmake -DSOURCE_DIR=<repo> -P check_includes.cmake
# Each rule: a folder, and the include prefixes none of its files may name. CMake's link
# graph enforces the same rules for libraries (a target that links what it may not include
# fails to build); this check also covers headers that no library compiles on its own.
set(dds_headers "fastdds/" "fastrtps/" "fdisim_msgsPubSubTypes" "fdisim_run_controlPubSubTypes"
  "fdisim_ctlPubSubTypes" "fdisim_diagnosisPubSubTypes")
set(above_algorithms "runtime/" "config/" "components/" "app/" "dds/" "yaml-cpp/"
  "fdisim_msgs.h" "fdisim_diagnosis.h" "fdisim_run_control.h" "fdisim_ctl.h" "fastcdr/")
set(rules
  "numerics|model/;plant/;control/;diagnosis/;${above_algorithms};${dds_headers}"
  "model|plant/;control/;diagnosis/;${above_algorithms};${dds_headers}"
  "plant|control/;diagnosis/;${above_algorithms};${dds_headers}"
  "control|diagnosis/;${above_algorithms};${dds_headers}"
  "diagnosis|plant/;control/;${above_algorithms};${dds_headers}"
  "runtime|config/;components/;app/;dds/;yaml-cpp/;${dds_headers}"
  "config|components/;app/;dds/;${dds_headers}"
  "components|app/;dds/;${dds_headers}"
  "app/run|app/cli/;dds/;${dds_headers}"
  "app/harness|app/cli/;dds/;${dds_headers}"
  "app/campaign|app/cli/;dds/;${dds_headers}"
  "app/plot|app/cli/;dds/;${dds_headers}"
  "app/view|app/cli/;dds/;${dds_headers}"
  "dds|app/cli/")

set(violations 0)
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 folder)
  list(REMOVE_AT parts 0)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${folder}/*.h" "${SOURCE_DIR}/${folder}/*.cpp"
    "${SOURCE_DIR}/${folder}/*.inl")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*" "\\1" target "${line}")
      foreach(forbidden IN LISTS parts)
        string(FIND "${target}" "${forbidden}" at)
        if(at EQUAL 0)
          file(RELATIVE_PATH rel "${SOURCE_DIR}" "${source}")
          message(SEND_ERROR "${rel}: includes \"${target}\": ${folder}/ may not include ${forbidden}")
          math(EXPR violations "${violations} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} layering violation(s)")
endif()
message(STATUS "layering: every include respects docs/ARCHITECTURE.md's layers")
