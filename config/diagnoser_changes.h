// SPDX-License-Identifier: MIT
#pragma once

#include "config/scenario.h"
#include "runtime/membership.h"

namespace fdisim::config {

/// The scenario's membership schedule: every diagnoser of `diagnosers:` that is not first
/// added by a change is present from step 0; the active one is `active_diagnoser` or else the
/// first of those; then every `diagnoser_changes` entry in order. Throws std::invalid_argument
/// (load_scenario has already refused a schedule that cannot apply, at its item).
runtime::Membership membership_of(const Scenario& scenario);

/// The step a change given at t_ns takes effect for a diagnoser of rate divider d:
/// ceil(t_ns / dt_ns), rounded up to a multiple of d.
std::int64_t change_step(const Scenario& scenario, std::int64_t t_ns, int divider);

}  // namespace fdisim::config
