// SPDX-License-Identifier: MIT
#include "app/campaign/diagnoser_model_error.h"

#include <stdexcept>

namespace fdisim::campaign {
namespace {

using model::AircraftParams;
using model::CoefficientTerms;
using model::SurfaceParams;

struct CoefficientName {
  const char* name;
  CoefficientTerms AircraftParams::*member;
};
constexpr CoefficientName kCoefficients[] = {
    {"CX", &AircraftParams::CX}, {"CY", &AircraftParams::CY}, {"CZ", &AircraftParams::CZ},
    {"Cl", &AircraftParams::Cl}, {"Cm", &AircraftParams::Cm}, {"Cn", &AircraftParams::Cn},
};

struct TermName {
  const char* name;
  double CoefficientTerms::*member;
};
constexpr TermName kTerms[] = {
    {"constant", &CoefficientTerms::constant},
    {"alpha", &CoefficientTerms::alpha},
    {"alpha2", &CoefficientTerms::alpha2},
    {"alpha3", &CoefficientTerms::alpha3},
    {"alpha4", &CoefficientTerms::alpha4},
    {"beta", &CoefficientTerms::beta},
    {"abs_beta", &CoefficientTerms::abs_beta},
    {"p_hat", &CoefficientTerms::p_hat},
    {"q_hat", &CoefficientTerms::q_hat},
    {"r_hat", &CoefficientTerms::r_hat},
    {"p", &CoefficientTerms::p},
    {"q", &CoefficientTerms::q},
    {"r", &CoefficientTerms::r},
};

struct SurfaceTermName {
  const char* name;
  double SurfaceParams::*member;
};
constexpr SurfaceTermName kSurfaceTerms[] = {
    {"dCX", &SurfaceParams::dCX}, {"dCY", &SurfaceParams::dCY}, {"dCZ", &SurfaceParams::dCZ},
    {"dCl", &SurfaceParams::dCl}, {"dCm", &SurfaceParams::dCm}, {"dCn", &SurfaceParams::dCn},
};

}  // namespace

const std::vector<std::string>& model_error_terms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"mass_kg"};
    for (const CoefficientName& c : kCoefficients) {
      for (const TermName& t : kTerms) n.push_back(std::string(c.name) + "." + t.name);
    }
    for (const SurfaceTermName& t : kSurfaceTerms) n.emplace_back(t.name);
    return n;
  }();
  return names;
}

AircraftParams with_model_error(const AircraftParams& aircraft,
                                const std::vector<std::string>& terms,
                                const std::function<double()>& factor) {
  AircraftParams a = aircraft;
  for (const std::string& term : terms) {
    bool known = false;
    if (term == "mass_kg") {
      a.mass_kg *= factor();
      known = true;
    }
    for (const CoefficientName& c : kCoefficients) {
      for (const TermName& t : kTerms) {
        if (term == std::string(c.name) + "." + t.name) {
          (a.*c.member).*t.member *= factor();
          known = true;
        }
      }
    }
    for (const SurfaceTermName& t : kSurfaceTerms) {
      if (term != t.name) continue;
      for (SurfaceParams& s : a.surfaces) s.*t.member *= factor();
      known = true;
    }
    if (!known) throw std::invalid_argument("unknown model error term '" + term + "'");
  }
  return a;
}

}  // namespace fdisim::campaign
