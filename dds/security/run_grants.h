// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "dds/security/access_documents.h"
#include "dds/wiring.h"

namespace fdisim::dds::security {

/// Identities of a launched run besides its components.
inline constexpr const char* kCoordinatorIdentity = "coordinator";
inline constexpr const char* kCtlIdentity = "ctl";

/// One grant per member of the wiring (publish its own outputs and its reports, subscribe to
/// its inputs, the grants and the run's scenario), one for the coordinator (grants, scenario
/// and ctl answers out, reports and ctl commands in) and one for `fdisim ctl` (commands out,
/// answers in). A member can therefore publish neither another member's topic nor a grant.
std::vector<MemberGrant> run_grants(const Wiring& wiring);

}  // namespace fdisim::dds::security
