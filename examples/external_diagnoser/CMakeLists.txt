# SPDX-License-Identifier: MIT
# An external diagnoser process (docs/PROTOCOL.md): built from the fastddsgen output of idl/
# and Fast DDS / Fast CDR only. It must not see fdisim's runtime: no fdisim_options (whose
# include path is the source root), no fdisim library; the check below fails the configure
# step if someone adds one.
add_executable(fdisim_example_external_diagnoser external_diagnoser.cpp)
target_compile_options(fdisim_example_external_diagnoser PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fdisim_example_external_diagnoser PRIVATE
  fdisim_msgs_pubsub fdisim_run_control_pubsub fastrtps fastcdr)

set(allowed fdisim_msgs fdisim_msgs_pubsub fdisim_run_control fdisim_run_control_pubsub
  fastrtps fastcdr)
get_target_property(linked fdisim_example_external_diagnoser LINK_LIBRARIES)
foreach(lib IN LISTS linked)
  if(NOT lib IN_LIST allowed)
    message(FATAL_ERROR "examples/external_diagnoser links ${lib}: it may link only the "
      "generated types of idl/ and Fast DDS / Fast CDR (${allowed})")
  endif()
endforeach()
get_target_property(includes fdisim_example_external_diagnoser INCLUDE_DIRECTORIES)
if(includes)
  message(FATAL_ERROR "examples/external_diagnoser: no include directories beyond the "
    "generated types' (found ${includes})")
endif()
