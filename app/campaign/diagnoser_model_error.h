// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/aircraft_params.h"

// The diagnoser's own model error (campaign `diagnoser_model_error`): named coefficients of an
// aircraft model, each scaled by a factor of its own. Only ever applied to the model a
// diagnoser is handed; the plant keeps the truth.
namespace fdisim::campaign {

/// The names a model error can scale, in their fixed draw order: `mass_kg`, the aerodynamic
/// terms `<C>.<term>` (C in CX CY CZ Cl Cm Cn; term constant, alpha .. alpha4, beta, abs_beta,
/// p_hat, q_hat, r_hat, p, q, r: model/aircraft_params.h) and the surface effects dCX .. dCn
/// (scaled surface by surface, each with its own factor).
const std::vector<std::string>& model_error_terms();

/// The aircraft with each of `terms` multiplied by factor() (called once per term, in the
/// order of `terms`; a surface term once per surface, in the aircraft's order). A term that is
/// zero stays zero. Throws std::invalid_argument for a name not in model_error_terms().
model::AircraftParams with_model_error(const model::AircraftParams& aircraft,
                                       const std::vector<std::string>& terms,
                                       const std::function<double()>& factor);

}  // namespace fdisim::campaign
