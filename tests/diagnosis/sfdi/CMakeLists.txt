# SPDX-License-Identifier: MIT
fdisim_add_test(test_sfdi
  SOURCES
    dare_test.cpp
    decision_test.cpp
    observer_test.cpp
  LIBS fdisim_sfdi fdisim_plant fdisim_config)
