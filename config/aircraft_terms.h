// SPDX-License-Identifier: MIT
#pragma once

#include "model/aircraft_params.h"

// The aerodynamic coefficients and their terms by their names in the aircraft file
// (docs/SCENARIO.md, Aircraft file): the file's reader and writer and a campaign's model-error
// dispersion (which names `Cm.alpha`, `dCl`, ...) share these tables.
namespace fdisim::config::aircraft_terms {

struct Coefficient {
  const char* key;
  model::CoefficientTerms model::AircraftParams::*member;
};
inline constexpr Coefficient kCoefficients[] = {
    {"CX", &model::AircraftParams::CX}, {"CY", &model::AircraftParams::CY},
    {"CZ", &model::AircraftParams::CZ}, {"Cl", &model::AircraftParams::Cl},
    {"Cm", &model::AircraftParams::Cm}, {"Cn", &model::AircraftParams::Cn},
};

struct Term {
  const char* key;
  double model::CoefficientTerms::*member;
};
inline constexpr Term kTerms[] = {
    {"constant", &model::CoefficientTerms::constant},
    {"alpha", &model::CoefficientTerms::alpha},
    {"alpha2", &model::CoefficientTerms::alpha2},
    {"alpha3", &model::CoefficientTerms::alpha3},
    {"alpha4", &model::CoefficientTerms::alpha4},
    {"beta", &model::CoefficientTerms::beta},
    {"abs_beta", &model::CoefficientTerms::abs_beta},
    {"p_hat", &model::CoefficientTerms::p_hat},
    {"q_hat", &model::CoefficientTerms::q_hat},
    {"r_hat", &model::CoefficientTerms::r_hat},
    {"p", &model::CoefficientTerms::p},
    {"q", &model::CoefficientTerms::q},
    {"r", &model::CoefficientTerms::r},
};

/// A surface's effect on each coefficient (per radian of deflection).
struct SurfaceTerm {
  const char* key;
  double model::SurfaceParams::*member;
};
inline constexpr SurfaceTerm kSurfaceTerms[] = {
    {"dCX", &model::SurfaceParams::dCX}, {"dCY", &model::SurfaceParams::dCY},
    {"dCZ", &model::SurfaceParams::dCZ}, {"dCl", &model::SurfaceParams::dCl},
    {"dCm", &model::SurfaceParams::dCm}, {"dCn", &model::SurfaceParams::dCn},
};

}  // namespace fdisim::config::aircraft_terms
