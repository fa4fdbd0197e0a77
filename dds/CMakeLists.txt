# SPDX-License-Identifier: MIT
# The multi-process runtime over Fast DDS: DDS ports, member processes, the coordinator,
# launch. The only targets that link Fast DDS (tests/layering checks the includes).
add_library(fdisim_dds STATIC
  component_process.cpp
  control.cpp
  dds_ports.cpp
  participant.cpp
  scenario_check.cpp
  transport_options.cpp
  wiring.cpp
  coordinator/coordinator.cpp
  coordinator/heartbeat.cpp
  coordinator/ledger.cpp
  launch/coordinator_watch.cpp
  launch/domain_claim.cpp
  launch/launch.cpp
  launch/shm_cleanup.cpp
  security/access_documents.cpp
  security/credentials.cpp
  security/run_grants.cpp)
target_link_libraries(fdisim_dds
  PUBLIC fdisim_run fdisim_view fdisim_msgs_pubsub fdisim_run_control_pubsub fastrtps
  PRIVATE fdisim_options fdisim_version nlohmann_json::nlohmann_json CLI11::CLI11 OpenSSL::Crypto)
