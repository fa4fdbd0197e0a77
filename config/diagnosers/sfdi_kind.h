// SPDX-License-Identifier: MIT
#pragma once

#include "config/diagnoser_kinds.h"

namespace fdisim::config {

/// Kind `sfdi`: the SFDI observer of diagnosis/sfdi (README "SFDI observer").
DiagnoserKind sfdi_kind();

}  // namespace fdisim::config
