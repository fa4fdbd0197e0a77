# SPDX-License-Identifier: MIT
# fdisim_generate_idl(<target> IDL <file.idl>...)
# Runs fastddsgen at build time into the build tree (generated code is never committed) and
# makes two libraries: <target> (the plain types; Fast CDR only) and <target>_pubsub (the
# TopicDataTypes; Fast DDS).
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

function(fdisim_generate_idl target)
  cmake_parse_arguments(ARG "" "" "IDL" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(type_sources)
  set(pubsub_sources)
  set(outputs)
  set(abs_idls)
  foreach(idl IN LISTS ARG_IDL)
    get_filename_component(abs ${idl} ABSOLUTE)
    get_filename_component(stem ${idl} NAME_WE)
    list(APPEND abs_idls ${abs})
    list(APPEND outputs
      ${out_dir}/${stem}.h ${out_dir}/${stem}.cxx
      ${out_dir}/${stem}PubSubTypes.h ${out_dir}/${stem}PubSubTypes.cxx)
    list(APPEND type_sources ${out_dir}/${stem}.cxx)
    list(APPEND pubsub_sources ${out_dir}/${stem}PubSubTypes.cxx)
  endforeach()
  # One fastddsgen call for all files of the target: fastddsgen also writes the code of every
  # #include-d IDL, so one call per file made two calls write the same files at once under
  # make -j (a truncated fdisim_msgs.h was seen). -replace: without it fastddsgen silently
  # keeps stale files (FAST-DDS-NOTES.md).
  list(JOIN ARG_IDL " " idl_names)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -d ${out_dir} -I ${CMAKE_CURRENT_SOURCE_DIR} ${abs_idls}
    DEPENDS ${abs_idls}
    COMMENT "fastddsgen ${idl_names}"
    VERBATIM)
  # Both libraries compile generated files: one target owns the generation so that the two
  # never run the command concurrently (CMake's rule for outputs used by several targets).
  add_custom_target(${target}_generate DEPENDS ${outputs})

  add_library(${target} STATIC ${type_sources})
  target_include_directories(${target} SYSTEM PUBLIC ${out_dir})
  target_link_libraries(${target} PUBLIC fastcdr fastrtps)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_dependencies(${target} ${target}_generate)

  add_library(${target}_pubsub STATIC ${pubsub_sources})
  target_link_libraries(${target}_pubsub PUBLIC ${target} fastrtps)
  set_target_properties(${target}_pubsub PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_dependencies(${target}_pubsub ${target}_generate)
endfunction()
