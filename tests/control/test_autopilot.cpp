// SPDX-License-Identifier: MIT
// Unit tests of the autopilot block alone: allocation, feed-forward, validation, anti-windup.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "control/autopilot.h"
#include "control/autopilot_setup.h"
#include "numerics/units.h"
#include "tests/support/smac_aircraft.h"

namespace {

using fdisim::control::AllocatedSurface;
using fdisim::control::Autopilot;
using fdisim::control::AutopilotMeasurement;
using fdisim::model::SurfaceVector;

using fdisim::numerics::kDegToRad;

// A trim point that is not all zeros, so feed-forward is visible.
Autopilot::Params smac_params() {
  Autopilot::Params p;
  p.surfaces = fdisim::control::allocated_surfaces(fdisim::testing::smac_aircraft());
  p.trim_deflection_rad.resize(5);
  p.trim_deflection_rad << 0.001, -0.001, -0.025, -0.025, 0.0;
  p.trim_throttle = 0.4;
  p.trim_pitch_rad = 0.08;
  return p;
}

// Net moment coefficients of deflections relative to trim: sum_i dc_i (delta_i - trim_i).
Eigen::Vector3d net_moment(const Autopilot::Params& p, const SurfaceVector& command) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.surfaces.size(); ++i) {
    const double d =
        command[static_cast<Eigen::Index>(i)] - p.trim_deflection_rad[static_cast<Eigen::Index>(i)];
    m += d * Eigen::Vector3d(p.surfaces[i].dCl, p.surfaces[i].dCm, p.surfaces[i].dCn);
  }
  return m;
}

AutopilotMeasurement at_reference(const Autopilot::Params& p) {
  AutopilotMeasurement y;
  y.euler_rad = Eigen::Vector3d(0.0, p.trim_pitch_rad, p.reference.heading_rad);
  y.airspeed_mps = p.reference.airspeed_mps;
  y.altitude_m = p.reference.altitude_m;
  return y;
}

}  // namespace

SCENARIO("The allocator makes the demanded moment on its own axis only",
         "[autopilot][allocation]") {
  GIVEN("the SMAC-FDI surfaces (Table A1) at a trim point") {
    const Autopilot::Params p = smac_params();
    const Autopilot ap(p);
    SurfaceVector command;

    WHEN("a pure roll demand is allocated") {
      ap.allocate(Eigen::Vector3d(0.002, 0.0, 0.0), command);
      THEN("the ailerons move differentially: roll moment as demanded, no pitch or yaw moment") {
        const Eigen::Vector3d m = net_moment(p, command);
        CHECK(m.x() == Approx(0.002).epsilon(1e-12));
        CHECK(std::abs(m.y()) < 1e-15);
        CHECK(std::abs(m.z()) < 1e-15);
        CHECK(command[0] - p.trim_deflection_rad[0] ==
              Approx(-(command[1] - p.trim_deflection_rad[1])).epsilon(1e-12));
        CHECK(command[2] == p.trim_deflection_rad[2]);
        CHECK(command[3] == p.trim_deflection_rad[3]);
        CHECK(command[4] == p.trim_deflection_rad[4]);
      }
    }
    WHEN("a pure pitch demand is allocated") {
      ap.allocate(Eigen::Vector3d(0.0, -0.01, 0.0), command);
      THEN("the elevators move symmetrically: pitch moment as demanded, no roll or yaw moment") {
        const Eigen::Vector3d m = net_moment(p, command);
        CHECK(m.y() == Approx(-0.01).epsilon(1e-12));
        CHECK(std::abs(m.x()) < 1e-15);
        CHECK(std::abs(m.z()) < 1e-15);
        CHECK(command[2] == Approx(command[3]).epsilon(1e-12));
        CHECK(command[0] == p.trim_deflection_rad[0]);
        CHECK(command[1] == p.trim_deflection_rad[1]);
      }
    }
    WHEN("a pure yaw demand is allocated") {
      ap.allocate(Eigen::Vector3d(0.0, 0.0, 0.001), command);
      THEN("only the rudder moves, by demand / dCn") {
        const Eigen::Vector3d m = net_moment(p, command);
        CHECK(m.z() == Approx(0.001).epsilon(1e-12));
        CHECK(std::abs(m.x()) < 1e-15);
        CHECK(std::abs(m.y()) < 1e-15);
        CHECK(command[4] == Approx(0.001 / 5.34e-2).epsilon(1e-12));
      }
    }
    WHEN("the demands exceed what the surfaces can give") {
      ap.allocate(Eigen::Vector3d(1.0, -1.0, 1.0), command);
      THEN("every surface is clamped to its limits, in the sense of its effectiveness") {
        CHECK(command[0] == p.surfaces[0].min_rad);  // dCl < 0
        CHECK(command[1] == p.surfaces[1].max_rad);
        CHECK(command[2] == p.surfaces[2].min_rad);  // dCm > 0, negative demand
        CHECK(command[3] == p.surfaces[3].min_rad);
        CHECK(command[4] == p.surfaces[4].max_rad);
      }
    }
  }

  GIVEN("a group changed in the aircraft description: a cloned aileron, a dropped elevator") {
    Autopilot::Params p = smac_params();
    AllocatedSurface clone = p.surfaces[1];
    clone.name = "aileron3";
    clone.dCl = 0.5 * p.surfaces[1].dCl;
    p.surfaces.insert(p.surfaces.begin() + 2, clone);
    p.surfaces.erase(p.surfaces.begin() + 4);  // elevator2
    p.trim_deflection_rad.resize(5);
    p.trim_deflection_rad << 0.0, 0.0, 0.0, -0.05, 0.0;
    const Autopilot ap(p);
    SurfaceVector command;

    WHEN("roll and pitch demands are allocated") {
      ap.allocate(Eigen::Vector3d(0.001, 0.004, 0.0), command);
      THEN("each group still makes its demand, each surface in proportion to its effectiveness") {
        const Eigen::Vector3d m = net_moment(p, command);
        CHECK(m.x() == Approx(0.001 + 0.004 * -0.485e-2 / 2.725e-1).epsilon(1e-12));
        CHECK(m.y() ==
              Approx(0.004 + (command[0] + command[1] + command[2]) * 0.389e-1).epsilon(1e-12));
        CHECK(command[2] == Approx(0.5 * command[1]).epsilon(1e-12));
        CHECK(command[3] + 0.05 == Approx(0.004 / 2.725e-1).epsilon(1e-12));
      }
    }
  }
}

SCENARIO("At the reference and trim, the autopilot holds the trim", "[autopilot]") {
  GIVEN("an autopilot engaged at a trim point") {
    const Autopilot::Params p = smac_params();
    Autopilot ap(p);
    WHEN("every measurement equals its reference or trim value, for many steps") {
      Autopilot::Output out;
      for (int k = 0; k < 1000; ++k) out = ap.step(at_reference(p));
      THEN("the commands are the trim deflections and the trim throttle") {
        REQUIRE(out.command_rad.size() == 5);
        for (int i = 0; i < 5; ++i) CHECK(out.command_rad[i] == p.trim_deflection_rad[i]);
        CHECK(out.throttle_cmd == p.trim_throttle);
      }
    }
  }
}

SCENARIO("The sense of each loop", "[autopilot]") {
  GIVEN("an autopilot at trim") {
    const Autopilot::Params p = smac_params();
    Autopilot ap(p);
    AutopilotMeasurement y = at_reference(p);
    WHEN("the aircraft is 10 m low, 2 m/s slow, 5 deg left of its heading") {
      y.altitude_m -= 10.0;
      y.airspeed_mps -= 2.0;
      y.euler_rad.z() -= 5.0 * kDegToRad;
      Autopilot::Output out;
      for (int k = 0; k < 400; ++k) out = ap.step(y);
      THEN("it asks for nose up, more throttle and a right roll") {
        const Eigen::Vector3d m = net_moment(p, out.command_rad);
        CHECK(m.y() > 0.0);
        CHECK(m.x() > 0.0);
        CHECK(out.throttle_cmd > p.trim_throttle);
      }
    }
  }
}

SCENARIO("The lateral accelerometer's sideslip terms", "[autopilot]") {
  GIVEN("an autopilot at trim, and a lateral specific force of -0.15 m/s^2 (beta ~ +0.6 deg)") {
    Autopilot::Params p = smac_params();
    AutopilotMeasurement y = at_reference(p);
    y.accel_B_mps2 = Eigen::Vector3d(0.0, -0.15, -9.81);
    auto yaw_after = [&](const Autopilot::Params& params, int steps) {
      Autopilot ap(params);
      Autopilot::Output out;
      for (int k = 0; k < steps; ++k) out = ap.step(y);
      return net_moment(params, out.command_rad).z();
    };
    WHEN("the lateral-accel gains are 0 (the default)") {
      THEN("a_y is not used: the commands are those without it, bit for bit") {
        AutopilotMeasurement without = y;
        without.accel_B_mps2.setZero();
        Autopilot a(p), b(p);
        for (int k = 0; k < 200; ++k) {
          const Autopilot::Output oa = a.step(y), ob = b.step(without);
          const std::size_t bytes = sizeof(double) * 5;
          REQUIRE(std::memcmp(oa.command_rad.data(), ob.command_rad.data(), bytes) == 0);
        }
      }
    }
    WHEN("k_lateral_accel is 0.02 with a 0.05 s filter") {
      p.gains.k_lateral_accel = 0.02;
      p.gains.tau_lateral_accel_s = 0.05;
      p.gains.ki_sideslip = 0.0;
      THEN("after the filter has settled the yaw moment is k (-a_y), nose into the wind") {
        CHECK(yaw_after(p, 200) == Approx(0.02 * 0.15).epsilon(1e-3));
      }
    }
    WHEN("ki_lateral_accel is 0.01 (no proportional term)") {
      p.gains.ki_lateral_accel = 0.01;
      p.gains.ki_sideslip = 0.0;
      THEN("the sideslip integrator grows by ki (-a_y) per second") {
        const double after_1s = yaw_after(p, 200), after_2s = yaw_after(p, 400);
        CHECK(after_2s - after_1s == Approx(0.01 * 0.15 * 1.0).epsilon(0.01));
      }
    }
  }
}

SCENARIO("Integrators do not wind up", "[autopilot][anti-windup]") {
  GIVEN("an autopilot held far from its reference for 10 minutes") {
    const Autopilot::Params p = smac_params();
    Autopilot ap(p);
    AutopilotMeasurement y = at_reference(p);
    y.altitude_m -= 500.0;
    y.airspeed_mps -= 20.0;
    y.euler_rad.x() = -1.0;
    y.beta_rad = 0.3;
    for (int k = 0; k < 120000; ++k) ap.step(y);
    THEN("every integrator stays within its authority") {
      const auto& s = ap.state();
      const auto& g = p.gains;
      CHECK(std::abs(s.i_airspeed) <= g.i_airspeed_limit);
      CHECK(std::abs(s.i_altitude_rad) <= g.i_altitude_limit);
      CHECK(std::abs(s.i_pitch) <= g.i_pitch_limit);
      CHECK(std::abs(s.i_heading_rad) <= g.i_heading_limit);
      CHECK(std::abs(s.i_roll) <= g.i_roll_limit);
      CHECK(std::abs(s.i_sideslip) <= g.i_sideslip_limit);
    }
    THEN("the airspeed integrator stopped where the throttle saturated, not at its limit") {
      CHECK(ap.state().i_airspeed <= 1.0 - p.trim_throttle);
      CHECK(ap.state().i_airspeed < p.gains.i_airspeed_limit);
    }
  }
}

SCENARIO("Pitot noise does not reach the throttle as chatter", "[autopilot]") {
  GIVEN("an autopilot at trim and an airspeed reading alternating by +-5 m/s every step") {
    const Autopilot::Params p = smac_params();
    Autopilot ap(p);
    AutopilotMeasurement y = at_reference(p);
    double previous = p.trim_throttle;
    double largest_change = 0.0;
    for (int k = 0; k < 4000; ++k) {
      y.airspeed_mps = p.reference.airspeed_mps + ((k % 2 == 0) ? 5.0 : -5.0);
      const double throttle = ap.step(y).throttle_cmd;
      largest_change = std::max(largest_change, std::abs(throttle - previous));
      previous = throttle;
    }
    THEN("the throttle moves by less than 0.1 % per step") { CHECK(largest_change < 1e-3); }
  }
}

SCENARIO("Bad parameters are refused at construction, naming the field", "[autopilot][params]") {
  auto refused_with = [](Autopilot::Params p, const std::string& field) {
    try {
      Autopilot ap(std::move(p));
    } catch (const std::invalid_argument& e) {
      INFO(e.what());
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  GIVEN("valid SMAC-FDI parameters") {
    const Autopilot::Params good = smac_params();
    REQUIRE_NOTHROW(Autopilot(good));
    THEN("each broken field is named") {
      Autopilot::Params p = good;
      p.dt_s = 0.0;
      CHECK(refused_with(p, "dt_s"));
      p = good;
      p.dt_s = -0.005;
      CHECK(refused_with(p, "dt_s"));
      p = good;
      p.trim_deflection_rad.resize(4);
      CHECK(refused_with(p, "trim_deflection_rad.size()"));
      p = good;
      p.surfaces.pop_back();  // no rudder
      p.trim_deflection_rad.resize(4);
      CHECK(refused_with(p, "\"rudder\""));
      p = good;
      p.surfaces[2].group = "flap";
      CHECK(refused_with(p, "surfaces[2] (elevator1).group"));
      p = good;
      p.surfaces[0].dCl = 0.0;
      p.surfaces[1].dCl = 0.0;
      CHECK(refused_with(p, "\"aileron\""));
      p = good;
      p.surfaces[4].min_rad = 0.5;
      CHECK(refused_with(p, "surfaces[4] (rudder).max_rad"));
      p = good;
      p.trim_deflection_rad[3] = 1.0;
      CHECK(refused_with(p, "trim_deflection_rad[3]"));
      p = good;
      p.trim_throttle = 1.5;
      CHECK(refused_with(p, "trim_throttle"));
      p = good;
      p.gains.k_roll = -1.0;
      CHECK(refused_with(p, "gains.k_roll"));
      p = good;
      p.gains.tau_airspeed_s = std::nan("");
      CHECK(refused_with(p, "gains.tau_airspeed_s"));
      p = good;
      p.surfaces.clear();
      p.trim_deflection_rad.resize(0);
      CHECK(refused_with(p, "surfaces.size()"));
    }
  }
}

SCENARIO("Heading error is taken the short way round", "[autopilot]") {
  GIVEN("a reference heading of 179 deg and an aircraft at -179 deg (2 deg to its right)") {
    Autopilot::Params p = smac_params();
    p.reference.heading_rad = 179.0 * kDegToRad;
    Autopilot ap(p);
    AutopilotMeasurement y = at_reference(p);
    y.euler_rad.z() = -179.0 * kDegToRad;
    Autopilot::Output out;
    for (int k = 0; k < 200; ++k) out = ap.step(y);
    THEN("it rolls left, gently") {
      const Eigen::Vector3d m = net_moment(p, out.command_rad);
      CHECK(m.x() < 0.0);
      CHECK(std::abs(ap.state().euler_f_rad.z()) > 178.0 * kDegToRad);
    }
  }
}

SCENARIO("A non-finite measurement does not poison the autopilot", "[autopilot]") {
  GIVEN("an autopilot at trim") {
    const Autopilot::Params p = smac_params();
    Autopilot ap(p);
    AutopilotMeasurement y = at_reference(p);
    ap.step(y);
    WHEN("one step brings NaN airspeed, infinite yaw and NaN sideslip") {
      AutopilotMeasurement bad = y;
      bad.airspeed_mps = std::nan("");
      bad.euler_rad.z() = INFINITY;
      bad.beta_rad = std::nan("");
      const Autopilot::Output during = ap.step(bad);
      Autopilot::Output after;
      for (int k = 0; k < 10; ++k) after = ap.step(y);
      THEN("those channels are held and counted, and the commands stay the trim") {
        CHECK(ap.state().rejected_samples == 3);
        CHECK(during.throttle_cmd == p.trim_throttle);
        for (int i = 0; i < 5; ++i) CHECK(after.command_rad[i] == p.trim_deflection_rad[i]);
        CHECK(after.throttle_cmd == p.trim_throttle);
      }
    }
  }
}

// Per-surface availability (reconfiguration around an isolated surface).
namespace {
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
  CHECK(reduced[3] - p.trim_deflection_rad[3] ==
        Approx(2.0 * (full[3] - p.trim_deflection_rad[3])));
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
  AutopilotMeasurement y;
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
