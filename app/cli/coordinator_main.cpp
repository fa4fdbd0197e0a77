// SPDX-License-Identifier: MIT
// fdisim-coordinator SCENARIO [--domain D] ...: admits the members, grants time, ends the run.
#include "dds/coordinator/coordinator.h"

int main(int argc, char** argv) { return fdisim::coordinator::run_process(argc, argv); }
