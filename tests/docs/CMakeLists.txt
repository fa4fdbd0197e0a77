# SPDX-License-Identifier: MIT
# Every YAML snippet of the README and docs/ is loaded by the reader it is meant for.
fdisim_add_test(test_doc_snippets
  SOURCES test_doc_snippets.cpp doc_yaml_blocks.cpp yaml_merge.cpp
  LIBS fdisim_campaign fdisim_config)
