// SPDX-License-Identifier: MIT
#include "app/campaign/diagnoser_model_error.h"

#include <stdexcept>

#include "config/aircraft_terms.h"

namespace fdisim::campaign {
namespace {

using model::AircraftParams;
using model::CoefficientTerms;
using model::SurfaceParams;

using config::aircraft_terms::kCoefficients;
using config::aircraft_terms::kSurfaceTerms;
using config::aircraft_terms::kTerms;
using CoefficientName = config::aircraft_terms::Coefficient;
using TermName = config::aircraft_terms::Term;
using SurfaceTermName = config::aircraft_terms::SurfaceTerm;

}  // namespace

const std::vector<std::string>& model_error_terms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"mass_kg"};
    for (const CoefficientName& c : kCoefficients) {
      for (const TermName& t : kTerms) n.push_back(std::string(c.key) + "." + t.key);
    }
    for (const SurfaceTermName& t : kSurfaceTerms) n.emplace_back(t.key);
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
        if (term == std::string(c.key) + "." + t.key) {
          (a.*c.member).*t.member *= factor();
          known = true;
        }
      }
    }
    for (const SurfaceTermName& t : kSurfaceTerms) {
      if (term != t.key) continue;
      for (SurfaceParams& s : a.surfaces) s.*t.member *= factor();
      known = true;
    }
    if (!known) throw std::invalid_argument("unknown model error term '" + term + "'");
  }
  return a;
}

}  // namespace fdisim::campaign
