// SPDX-License-Identifier: MIT
// The Rupp aircraft file against Rupp's own linearisation (Appendix A.3, Eq. A.7): the
// damaged Appendix A.2 was rebuilt so that these entries come out; finite differences of
// the nonlinear model at Rupp's set point must reproduce them. And surface cloning (sec. 5.2).
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "config/scenario.h"
#include "model/aircraft_model.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

AircraftParams rupp() {
  return fdisim::config::load_aircraft(std::string(FDISIM_SOURCE_DIR) +
                                       "/deploy/aircraft/rupp.yaml");
}

// Rupp sec. 3.5 set point: u = 38.3988, w = 1.08312 m/s, level, no rates, surfaces at 0.
RigidBodyState set_point() {
  RigidBodyState x;
  x.velocity_B_mps = Eigen::Vector3d(38.3988, 0.0, 1.08312);
  return x;
}

// d(omega_dot)/d(omega_j) by central differences.
Eigen::Vector3d d_omega_dot_d_omega(const AircraftModel& m, const ControlState& u, int j) {
  const double h = 1e-6;
  RigidBodyState a = set_point(), b = set_point();
  a.omega_B_radps[j] += h;
  b.omega_B_radps[j] -= h;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  return (m.derivative(a, u, zero).omega_B_radps2 - m.derivative(b, u, zero).omega_B_radps2) /
         (2 * h);
}

Eigen::Vector3d d_omega_dot_d_surface(const AircraftModel& m, ControlState u, int i) {
  const double h = 1e-6;
  ControlState a = u, b = u;
  a.deflection_rad[i] += h;
  b.deflection_rad[i] -= h;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  return (m.derivative(set_point(), a, zero).omega_B_radps2 -
          m.derivative(set_point(), b, zero).omega_B_radps2) /
         (2 * h);
}

}  // namespace

TEST_CASE("The Rupp aircraft reproduces Rupp's linearised rate dynamics (Eq. A.7)",
          "[plant][rupp]") {
  const AircraftParams p = rupp();
  CHECK(p.mass_kg == 28.0);
  CHECK(p.force_axes == ForceAxes::wind);
  const AircraftModel m(p);
  ControlState u;
  u.deflection_rad = SurfaceVector::Zero(static_cast<Eigen::Index>(p.surfaces.size()));
  u.throttle = 50.0 / p.thrust.max_thrust_N;
  const Eigen::Vector3d dp = d_omega_dot_d_omega(m, u, 0);
  const Eigen::Vector3d dq = d_omega_dot_d_omega(m, u, 1);
  const Eigen::Vector3d dr = d_omega_dot_d_omega(m, u, 2);
  // A.7 rows p, q, r; columns p, q, r. Tolerance 0.5 %: Rupp prints 6 digits.
  CHECK(dp.x() == Approx(-88.0302).epsilon(5e-3));
  CHECK(dp.z() == Approx(6.90975).epsilon(5e-3));
  CHECK(dq.y() == Approx(-30.4133).epsilon(5e-3));
  CHECK(dr.x() == Approx(24.5158).epsilon(5e-3));
  CHECK(dr.z() == Approx(-32.3376).epsilon(5e-3));
  CHECK(std::abs(dp.y()) < 1e-6);
  // B columns xi (aileron), eta (elevator), zeta (rudder).
  const Eigen::Vector3d da = d_omega_dot_d_surface(m, u, p.surface_index("aileron"));
  const Eigen::Vector3d de = d_omega_dot_d_surface(m, u, p.surface_index("elevator"));
  const Eigen::Vector3d dz = d_omega_dot_d_surface(m, u, p.surface_index("rudder"));
  CHECK(da.x() == Approx(88.0302).epsilon(5e-3));
  CHECK(da.z() == Approx(-6.90975).epsilon(5e-3));
  CHECK(de.y() == Approx(49.2696).epsilon(5e-3));
  CHECK(dz.x() == Approx(-6.90975).epsilon(5e-3));
  CHECK(dz.z() == Approx(30.9557).epsilon(5e-3));
}

TEST_CASE("A cloned surface acts like its source times its efficiency (Rupp Eq. 5.16)",
          "[plant][rupp]") {
  AircraftParams p = rupp();
  const SurfaceParams& aileron = p.surfaces[static_cast<std::size_t>(p.surface_index("aileron"))];
  p.surfaces.push_back(cloned_surface(aileron, "aileron2", 0.6));
  const AircraftModel m(p);
  ControlState u;
  u.deflection_rad = SurfaceVector::Zero(static_cast<Eigen::Index>(p.surfaces.size()));
  const Eigen::Vector3d d1 = d_omega_dot_d_surface(m, u, p.surface_index("aileron"));
  const Eigen::Vector3d d2 = d_omega_dot_d_surface(m, u, p.surface_index("aileron2"));
  CHECK(d2.x() == Approx(52.8181).epsilon(5e-3));  // Rupp A.7, B(1,2)
  CHECK(d2.x() == Approx(0.6 * d1.x()).epsilon(1e-9));
  CHECK(p.surfaces.back().group == "aileron");
  CHECK(p.surfaces.back().rate_limit_radps == aileron.rate_limit_radps);
  CHECK_THROWS_AS(cloned_surface(aileron, "x", 0.0), std::invalid_argument);
}
