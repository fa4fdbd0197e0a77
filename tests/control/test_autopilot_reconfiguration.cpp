// SPDX-License-Identifier: MIT
// The autopilot's per-surface availability (reconfiguration around an isolated surface).
#include <catch2/catch.hpp>

#include <cstring>

#include "control/autopilot.h"
#include "control/autopilot_setup.h"
#include "tests/support/smac_aircraft.h"

namespace {

using fdisim::control::Autopilot;
using fdisim::plant::SurfaceVector;

Autopilot::Params smac_params() {
  Autopilot::Params p;
  p.surfaces = fdisim::control::allocated_surfaces(fdisim::testing::smac_aircraft());
  p.trim_deflection_rad.resize(5);
  p.trim_deflection_rad << 0.001, -0.001, -0.025, -0.025, 0.0;
  p.trim_throttle = 0.4;
  p.trim_pitch_rad = 0.08;
  return p;
}

Eigen::Vector3d net_moment(const Autopilot::Params& p, const SurfaceVector& command) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.surfaces.size(); ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    m += (command[e] - p.trim_deflection_rad[e]) *
         Eigen::Vector3d(p.surfaces[i].dCl, p.surfaces[i].dCm, p.surfaces[i].dCn);
  }
  return m;
}

// SMAC-FDI surfaces in aircraft order: aileron1, aileron2, elevator1, elevator2, rudder.
constexpr Autopilot::SurfaceMask kWithoutElevator1 = ~(Autopilot::SurfaceMask{1} << 2);
constexpr Autopilot::SurfaceMask kWithoutAileron2 = ~(Autopilot::SurfaceMask{1} << 1);

}  // namespace

TEST_CASE("an unavailable surface holds trim and its group makes the whole demand alone") {
  const Autopilot::Params p = smac_params();
  const Autopilot ap(p);
  SurfaceVector full, reduced;
  const Eigen::Vector3d demand(0.002, -0.01, 0.001);
  ap.allocate(demand, full);
  ap.allocate(demand, reduced, kWithoutElevator1);
  CHECK(reduced[2] == p.trim_deflection_rad[2]);
  // The same pitch moment from elevator2 alone: twice its share of the symmetric pair.
  CHECK(reduced[3] - p.trim_deflection_rad[3] == Approx(2.0 * (full[3] - p.trim_deflection_rad[3])));
  CHECK(net_moment(p, reduced).y() == Approx(demand.y()).epsilon(1e-12));
  // The other groups are untouched.
  CHECK(reduced[0] == full[0]);
  CHECK(reduced[1] == full[1]);
  CHECK(reduced[4] == full[4]);

  ap.allocate(demand, reduced, kWithoutAileron2);
  CHECK(reduced[1] == p.trim_deflection_rad[1]);
  CHECK(net_moment(p, reduced).x() == Approx(demand.x()).epsilon(1e-12));
}

TEST_CASE("with every surface available the allocation is bit-identical to the unmasked one") {
  const Autopilot::Params p = smac_params();
  Autopilot a(p), b(p);
  fdisim::control::AutopilotMeasurement y;
  y.euler_rad = Eigen::Vector3d(0.05, 0.1, 0.02);
  y.airspeed_mps = 29.0;
  y.altitude_m = 99.0;
  y.omega_B_radps = Eigen::Vector3d(0.01, -0.02, 0.003);
  for (int k = 0; k < 50; ++k) {
    const Autopilot::Output oa = a.step(y);
    const Autopilot::Output ob = b.step(y, Autopilot::kAllSurfaces);
    REQUIRE(std::memcmp(oa.command_rad.data(), ob.command_rad.data(), 5 * sizeof(double)) == 0);
  }
}

TEST_CASE("a group with no available surface keeps all of its surfaces") {
  const Autopilot::Params p = smac_params();
  const Autopilot ap(p);
  SurfaceVector full, none;
  const Eigen::Vector3d demand(0.0, 0.0, 0.002);
  ap.allocate(demand, full);
  ap.allocate(demand, none, ~(Autopilot::SurfaceMask{1} << 4));  // the only rudder
  CHECK(none[4] == full[4]);
  CHECK(none[4] != p.trim_deflection_rad[4]);
}
