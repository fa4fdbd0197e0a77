// SPDX-License-Identifier: MIT
// The FDI schemes that come with fdisim, one reader file each (config/diagnosers/).
#include "config/diagnoser_kinds.h"
#include "config/diagnosers/external_kind.h"
#include "config/diagnosers/mmae_kind.h"
#include "config/diagnosers/sfdi_kind.h"
#include "config/diagnosers/smac_fdi_kind.h"

namespace fdisim::config::detail {

void add_builtin_diagnoser_kinds(std::vector<DiagnoserKind>& kinds) {
  kinds.push_back(emmae_kind());
  kinds.push_back(external_kind());
  kinds.push_back(mmae_kind());
  kinds.push_back(sfdi_kind());
  kinds.push_back(smac_fdi_kind());
}

}  // namespace fdisim::config::detail
