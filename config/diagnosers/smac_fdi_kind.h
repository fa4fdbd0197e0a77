// SPDX-License-Identifier: MIT
#pragma once

#include "config/diagnoser_kinds.h"

namespace fdisim::config {

/// Kind `smac_fdi` (README, section SMAC-FDI; params in docs of the kind file).
DiagnoserKind smac_fdi_kind();

}  // namespace fdisim::config
