# SPDX-License-Identifier: MIT
# The multi-process runtime: coordinator book-keeping (no DDS) and launched runs (processes).
fdisim_add_test(dds_ledger SOURCES test_ledger.cpp LIBS fdisim_dds LABELS "dds;unit")
fdisim_add_test(dds_domain_claim SOURCES test_domain_claim.cpp LIBS fdisim_dds LABELS "dds;unit")
fdisim_add_test(dds_type_support SOURCES test_type_support.cpp LIBS fdisim_dds LABELS "dds;unit")
fdisim_add_test(dds_heartbeat SOURCES test_heartbeat.cpp LIBS fdisim_dds LABELS "dds;unit")
fdisim_add_test(dds_transport_options SOURCES test_transport_options.cpp
  LIBS fdisim_dds CLI11::CLI11 LABELS "dds;unit")
fdisim_add_test(dds_topic_names SOURCES test_topic_names.cpp process_fixture.cpp LIBS fdisim_dds
  LABELS "dds;unit")
fdisim_add_test(dds_launch SOURCES test_launch.cpp process_fixture.cpp
  LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS dds)
add_dependencies(dds_launch fdisim fdisim-sensors)
fdisim_add_test(dds_forged_reports SOURCES test_forged_reports.cpp process_fixture.cpp
  LIBS fdisim_dds LABELS dds)
add_dependencies(dds_forged_reports fdisim)
# Swapping diagnosers in launched runs and `fdisim ctl` (docs/ARCHITECTURE.md, Membership changes).
fdisim_add_test(dds_swap SOURCES test_swap_launch.cpp process_fixture.cpp
  LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS dds)
add_dependencies(dds_swap fdisim)
# DDS-Security of launched runs (docs/SECURITY.md): credentials, intruders, a member's limits.
fdisim_add_test(dds_credentials SOURCES test_credentials.cpp LIBS fdisim_dds OpenSSL::Crypto
  LABELS "dds;unit")
fdisim_add_test(dds_security SOURCES test_security.cpp process_fixture.cpp
  LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS dds)
add_dependencies(dds_security fdisim)
