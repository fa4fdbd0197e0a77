# SPDX-License-Identifier: MIT
# The component runtime: the component contract, ports and channels, the in-process bus,
# membership, sample digests and the run fingerprint. Samples are the generated IDL types
# (Fast CDR for their digests); no Fast DDS here.
add_library(fdisim_runtime STATIC
  component.cpp
  digest.cpp
  in_process_runner.cpp
  membership.cpp
  run_fingerprint.cpp)
target_link_libraries(fdisim_runtime PUBLIC fdisim_msgs fastcdr PRIVATE fdisim_options)
target_include_directories(fdisim_runtime PUBLIC ${PROJECT_SOURCE_DIR})
