// SPDX-License-Identifier: MIT
#pragma once

#include "config/scenario.h"
#include "config/yaml_reader.h"

// Rate settings that would make a run meaningless, refused as bad input when the scenario is
// read (issue 24: base_rate_hz 1 integrated the aircraft into NaN from step 4 and the run said
// ok; a recorder divider of 1e6 recorded nothing and reported metrics of 0).
namespace fdisim::config::detail {

/// RK4 is stable for h |lambda| up to 2.785 on the negative real axis (about 2.83 on the
/// imaginary one); with a margin, a substep h = dt / substeps must keep h |lambda| below this
/// for every eigenvalue of the aircraft linearised at its trim.
inline constexpr double kMaxStepTimesEigenvalue = 2.5;

/// The largest |lambda| of the aircraft's rigid-body dynamics (u v w p q r phi theta psi)
/// linearised at the trim of `s` [1/s]; 0 when the aircraft does not trim there (the run
/// reports that itself).
double fastest_mode_radps(const Scenario& s);

/// Refuses at `root`'s base_rate_hz (or, not given, at components.plant.substeps or the
/// root) a substep too long for the aircraft's fastest mode, and at components.recorder a
/// recorder that records fewer than two rows.
void check_rates(MapReader& root, const Scenario& s);

}  // namespace fdisim::config::detail
