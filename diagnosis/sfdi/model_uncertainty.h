// SPDX-License-Identifier: MIT
#pragma once

#include "model/aircraft_params.h"

namespace fdisim::diagnosis::sfdi {

/// The diagnoser's copy of the aircraft with its stability and control derivatives off by a
/// relative error (SFDI Sec. 4: "we modified the stability and control derivatives"): every
/// non-constant term of CX..Cn (alpha.., beta, rates) and every surface derivative is
/// multiplied by (1 + factor); the constant terms, mass, inertia and thrust are kept.
/// Throws std::invalid_argument unless -1 < factor < 1.
model::AircraftParams with_derivative_error(model::AircraftParams params, double factor);

}  // namespace fdisim::diagnosis::sfdi
