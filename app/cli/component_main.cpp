// SPDX-License-Identifier: MIT
// fdisim-<component> SCENARIO [--domain D] [--token T] [--transport X] [--record-dir DIR]:
// one member of a launched run, startable by hand (FDISIM_COMPONENT is set by CMake).
#include "dds/component_process.h"

int main(int argc, char** argv) {
  return fdisim::dds::run_component_process(FDISIM_COMPONENT, argc, argv);
}
