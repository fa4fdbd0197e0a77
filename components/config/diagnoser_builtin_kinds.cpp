// SPDX-License-Identifier: MIT
// The FDI schemes that come with fdisim, one reader file each (components/config/diagnosers/).
#include "components/config/diagnoser_kinds.h"
#include "components/config/diagnosers/mmae_kind.h"

namespace fdisim::config::detail {

void add_builtin_diagnoser_kinds(std::vector<DiagnoserKind>& kinds) {
  (void)kinds;  // the schemes register here as they land
  kinds.push_back(mmae_kind());
  kinds.push_back(emmae_kind());
}

}  // namespace fdisim::config::detail
