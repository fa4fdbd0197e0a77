// SPDX-License-Identifier: MIT
#pragma once

#include "config/diagnoser_kinds.h"

namespace fdisim::config {

/// Kind `mmae` (Rupp ch. 3); params: docs in README "MMAE and EMMAE".
DiagnoserKind mmae_kind();
/// Kind `emmae` (Rupp ch. 4).
DiagnoserKind emmae_kind();

}  // namespace fdisim::config
