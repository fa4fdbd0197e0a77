// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/model_uncertainty.h"

#include <stdexcept>

namespace fdisim::diagnosis::sfdi {
namespace {

void scale(model::CoefficientTerms& c, double s) {
  c.alpha *= s;
  c.alpha2 *= s;
  c.alpha3 *= s;
  c.alpha4 *= s;
  c.beta *= s;
  c.abs_beta *= s;
  c.p_hat *= s;
  c.q_hat *= s;
  c.r_hat *= s;
  c.p *= s;
  c.q *= s;
  c.r *= s;
}

}  // namespace

model::AircraftParams with_derivative_error(model::AircraftParams params, double factor) {
  if (!(factor > -1.0 && factor < 1.0)) {
    throw std::invalid_argument("sfdi.model_uncertainty must be in (-1, 1)");
  }
  const double s = 1.0 + factor;
  for (model::CoefficientTerms* c :
       {&params.CX, &params.CY, &params.CZ, &params.Cl, &params.Cm, &params.Cn}) {
    scale(*c, s);
  }
  for (model::SurfaceParams& surface : params.surfaces) {
    surface.dCX *= s;
    surface.dCY *= s;
    surface.dCZ *= s;
    surface.dCl *= s;
    surface.dCm *= s;
    surface.dCn *= s;
  }
  return params;
}

}  // namespace fdisim::diagnosis::sfdi
