// SPDX-License-Identifier: MIT
#include "model/aircraft_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "model/surface_vector.h"

namespace fdisim::model {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& expected, double found) {
  std::ostringstream msg;
  msg << "aircraft." << field << " must be " << expected << ", found " << found;
  throw std::invalid_argument(msg.str());
}

void require_positive(const std::string& field, double value) {
  // Written as !(value > 0) so that NaN is rejected too.
  if (!(value > 0.0)) fail(field, "> 0", value);
}

void require_non_negative(const std::string& field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) fail(field, ">= 0 and finite", value);
}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) fail(field, "finite", value);
}

void require_finite_positive(const std::string& field, double value) {
  require_positive(field, value);
  if (!std::isfinite(value)) fail(field, "finite", value);
}

void validate_terms(const std::string& name, const CoefficientTerms& c) {
  const std::pair<const char*, double> terms[] = {{"constant", c.constant},
                                                  {"alpha", c.alpha},
                                                  {"alpha2", c.alpha2},
                                                  {"alpha3", c.alpha3},
                                                  {"alpha4", c.alpha4},
                                                  {"beta", c.beta},
                                                  {"abs_beta", c.abs_beta},
                                                  {"p_hat", c.p_hat},
                                                  {"q_hat", c.q_hat},
                                                  {"r_hat", c.r_hat},
                                                  {"p", c.p},
                                                  {"q", c.q},
                                                  {"r", c.r}};
  for (const auto& [term, value] : terms) require_finite(name + "." + term, value);
}

void validate_inertia(const Eigen::Matrix3d& inertia) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      std::ostringstream field;
      field << "inertia_B_kgm2(" << i << "," << j << ")";
      require_finite(field.str(), inertia(i, j));
    }
  }
  const double scale = inertia.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(inertia(i, j) - inertia(j, i)) > 1e-12 * scale) {
        std::ostringstream msg;
        msg << "aircraft.inertia_B_kgm2 must be symmetric, found (" << i << "," << j
            << ") = " << inertia(i, j) << " but (" << j << "," << i << ") = " << inertia(j, i);
        throw std::invalid_argument(msg.str());
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia, Eigen::EigenvaluesOnly);
  const double smallest = eig.eigenvalues().minCoeff();
  if (!(smallest > 0.0)) {
    std::ostringstream msg;
    msg << "aircraft.inertia_B_kgm2 must be positive definite, found smallest eigenvalue "
        << smallest;
    throw std::invalid_argument(msg.str());
  }
}

void validate_surface(const SurfaceParams& s, std::size_t i) {
  std::ostringstream prefix_stream;
  prefix_stream << "surfaces[" << i << "]";
  const std::string prefix = prefix_stream.str();
  if (s.name.empty()) {
    throw std::invalid_argument("aircraft." + prefix + ".name must not be empty");
  }
  const std::string field = "surfaces[" + s.name + "]";
  require_finite(field + ".dCX", s.dCX);
  require_finite(field + ".dCY", s.dCY);
  require_finite(field + ".dCZ", s.dCZ);
  require_finite(field + ".dCl", s.dCl);
  require_finite(field + ".dCm", s.dCm);
  require_finite(field + ".dCn", s.dCn);
  require_finite(field + ".min_rad", s.min_rad);
  require_finite(field + ".max_rad", s.max_rad);
  if (!(s.min_rad < s.max_rad)) {
    std::ostringstream msg;
    msg << "aircraft." << field << ".min_rad must be < max_rad (" << s.max_rad << "), found "
        << s.min_rad;
    throw std::invalid_argument(msg.str());
  }
  require_finite_positive(field + ".rate_limit_radps", s.rate_limit_radps);
  require_finite_positive(field + ".time_constant_s", s.time_constant_s);
}

}  // namespace

void AircraftParams::validate() const {
  require_finite_positive("mass_kg", mass_kg);
  validate_inertia(inertia_B_kgm2);
  require_finite_positive("wing_area_m2", wing_area_m2);
  require_finite_positive("span_m", span_m);
  require_finite_positive("chord_m", chord_m);
  require_finite_positive("air_density_kgpm3", air_density_kgpm3);
  require_non_negative("gravity_mps2", gravity_mps2);
  validate_terms("CX", CX);
  validate_terms("CY", CY);
  validate_terms("CZ", CZ);
  validate_terms("Cl", Cl);
  validate_terms("Cm", Cm);
  validate_terms("Cn", Cn);
  require_non_negative("thrust.max_thrust_N", thrust.max_thrust_N);
  require_finite_positive("thrust.time_constant_s", thrust.time_constant_s);

  if (surfaces.empty()) {
    throw std::invalid_argument("aircraft.surfaces must not be empty, found 0 surfaces");
  }
  if (surfaces.size() > static_cast<std::size_t>(kMaxSurfaces)) {
    std::ostringstream msg;
    msg << "aircraft.surfaces must have at most " << kMaxSurfaces << " entries, found "
        << surfaces.size();
    throw std::invalid_argument(msg.str());
  }
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    validate_surface(surfaces[i], i);
    for (std::size_t j = 0; j < i; ++j) {
      if (surfaces[j].name == surfaces[i].name) {
        std::ostringstream msg;
        msg << "aircraft.surfaces[" << i << "].name must be unique, found '" << surfaces[i].name
            << "' also at surfaces[" << j << "]";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

int AircraftParams::surface_index(const std::string& surface_name) const {
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].name == surface_name) return static_cast<int>(i);
  }
  return -1;
}

SurfaceParams cloned_surface(const SurfaceParams& source, std::string name, double efficiency) {
  if (!(efficiency > 0.0 && std::isfinite(efficiency))) {
    throw std::invalid_argument("surface clone efficiency must be finite and > 0, found " +
                                std::to_string(efficiency));
  }
  SurfaceParams s = source;
  s.name = std::move(name);
  // Rupp Eq. 5.16: the clone's effect is c_i times the source's.
  s.dCX *= efficiency;
  s.dCY *= efficiency;
  s.dCZ *= efficiency;
  s.dCl *= efficiency;
  s.dCm *= efficiency;
  s.dCn *= efficiency;
  return s;
}

}  // namespace fdisim::model
