# SPDX-License-Identifier: MIT
# Campaigns: the file reader, the draws, the runner pool, the database, the report.
fdisim_add_test(test_campaign
  SOURCES test_campaign_file.cpp test_campaign_runner.cpp test_campaign_report.cpp
    test_campaign_envelope.cpp test_campaign_criteria.cpp
  LIBS fdisim_campaign)
# Two `fdisim campaign --shard` processes merged against one local run.
fdisim_add_test(test_campaign_shards
  SOURCES test_campaign_shards.cpp
  LIBS fdisim_campaign
  LABELS e2e)
