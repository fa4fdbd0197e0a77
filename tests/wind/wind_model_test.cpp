// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/wind_model.h"
#include "numerics/units.h"

using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

using fdisim::numerics::kPi;

Eigen::Quaterniond yaw_quaternion(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

WindParams turbulent_params(std::uint64_t seed) {
  WindParams p;
  p.seed = seed;
  p.dryden.enabled = true;
  p.dryden.wind_speed_20ft_mps = 15.4;  // moderate
  p.constant_N_mps = Eigen::Vector3d(2.0, -1.0, 0.0);
  GustParams g;
  g.amplitude_mps = Eigen::Vector3d(1.0, 0.5, 0.2);
  g.start_s = 0.5;
  p.gusts.push_back(g);
  return p;
}

// Varying inputs so that every code path of step() sees changing airspeed, altitude, attitude.
struct Inputs {
  double altitude_m, airspeed_mps;
  Eigen::Quaterniond q_NB;
};
Inputs inputs_at(std::int64_t k) {
  const double t = 0.005 * static_cast<double>(k);
  return {80.0 + 20.0 * std::sin(0.3 * t), 25.0 + 3.0 * std::cos(0.7 * t), yaw_quaternion(0.2 * t)};
}

bool same_sample(const WindSample& a, const WindSample& b) {
  return a.step == b.step && a.wind_N_mps == b.wind_N_mps && a.gust_N_mps == b.gust_N_mps &&
         a.linear_turbulence_B_mps == b.linear_turbulence_B_mps &&
         a.turbulence_rates_B_radps == b.turbulence_rates_B_radps;
}

// SFDI paper section 4: discrete gust v_Bwind = (3.5, 3.5, 3.0) m/s, length (120, 120, 80) m.
WindParams sfdi_gust_params() {
  WindParams p;
  p.dt_ns = 5'000'000;
  GustParams g;
  g.amplitude_mps = Eigen::Vector3d(3.5, 3.5, 3.0);
  g.length_m = Eigen::Vector3d(120.0, 120.0, 80.0);
  g.start_s = 10.0;
  g.frame = GustFrame::kBody;
  p.gusts.push_back(g);
  return p;
}

}  // namespace

SCENARIO("The turbulence is fixed by the seed", "[wind]") {
  GIVEN("two models with one seed and one with another") {
    WindModel a(turbulent_params(7)), b(turbulent_params(7)), c(turbulent_params(8));
    WHEN("all three run 4000 steps with the same varying inputs") {
      bool same = true, differs = false;
      for (std::int64_t k = 0; k < 4000; ++k) {
        const Inputs in = inputs_at(k);
        const WindSample& sa = a.step(k, in.altitude_m, in.airspeed_mps, in.q_NB);
        const WindSample& sb = b.step(k, in.altitude_m, in.airspeed_mps, in.q_NB);
        const WindSample& sc = c.step(k, in.altitude_m, in.airspeed_mps, in.q_NB);
        same = same && same_sample(sa, sb);
        differs = differs || sa.linear_turbulence_B_mps != sc.linear_turbulence_B_mps;
      }
      THEN("equal seeds agree bit for bit and different seeds differ") {
        CHECK(same);
        CHECK(differs);
      }
    }
    WHEN("a model runs n steps") {
      const int n = 1001;
      for (std::int64_t k = 0; k < n; ++k) {
        const Inputs in = inputs_at(k);
        a.step(k, in.altitude_m, in.airspeed_mps, in.q_NB);
      }
      THEN("it has drawn exactly six normals per step, the first call included") {
        RandomStream expected(7);
        for (int i = 0; i < 6 * n; ++i) expected.normal();
        RandomStream used = a.random_stream();
        CHECK(used.normal() == expected.normal());
        CHECK(used.uniform() == expected.uniform());
      }
    }
  }
}

SCENARIO("Constant wind passes through and disabled turbulence is exactly zero", "[wind]") {
  GIVEN("a constant wind, turbulence disabled, no gusts") {
    WindParams p;
    p.seed = 99;
    p.constant_N_mps = Eigen::Vector3d(3.0, -2.0, 0.5);
    WindModel wind(p);
    WHEN("it runs with varying attitude, airspeed and altitude") {
      bool exact = true;
      for (std::int64_t k = 0; k < 2000; ++k) {
        const Inputs in = inputs_at(k);
        const WindSample& s = wind.step(k, in.altitude_m, in.airspeed_mps, in.q_NB);
        exact = exact && s.wind_N_mps == p.constant_N_mps &&
                s.linear_turbulence_B_mps == Eigen::Vector3d::Zero() &&
                s.turbulence_rates_B_radps == Eigen::Vector3d::Zero() &&
                s.gust_N_mps == Eigen::Vector3d::Zero() && s.inputs_valid;
      }
      THEN("the wind is the constant exactly, the turbulence exactly zero") { CHECK(exact); }
      THEN("nothing was drawn from the stream") {
        RandomStream fresh(99);
        RandomStream used = wind.random_stream();
        CHECK(used.uniform() == fresh.uniform());
      }
    }
  }
}

SCENARIO("The turbulence is generated in body axes and rotated to NED", "[wind]") {
  GIVEN("turbulence only, the aircraft yawed 90 degrees") {
    WindParams p = turbulent_params(3);
    p.constant_N_mps.setZero();
    p.gusts.clear();
    WindModel wind(p);
    const Eigen::Quaterniond q = yaw_quaternion(0.5 * kPi);
    const WindSample& s = wind.step(0, 100.0, 25.0, q);
    THEN("wind_N = R_NB (u_g, v_g, w_g): body x points east, body y west") {
      const Eigen::Vector3d& t = s.linear_turbulence_B_mps;
      CHECK(s.wind_N_mps.x() == Approx(-t.y()).margin(1e-12));
      CHECK(s.wind_N_mps.y() == Approx(t.x()).margin(1e-12));
      CHECK(s.wind_N_mps.z() == Approx(t.z()).margin(1e-12));
      CHECK(t.norm() > 0.0);
    }
  }
}

SCENARIO("The low-altitude intensities follow MIL-F-8785C", "[wind]") {
  GIVEN("W20 = 15.4 m/s (moderate)") {
    WindParams p;
    p.dryden.wind_speed_20ft_mps = 15.4;
    WindModel wind(p);
    THEN("at 1000 ft sigma_u = sigma_v = sigma_w = 1.54 m/s and L_u = L_v = L_w = 1000 ft") {
      const DrydenIntensity i = wind.intensity(1000.0 * 0.3048);
      CHECK(i.sigma_mps.x() == Approx(1.54));
      CHECK(i.sigma_mps.y() == Approx(1.54));
      CHECK(i.sigma_mps.z() == Approx(1.54));
      CHECK(i.scale_length_m.x() == Approx(304.8));
      CHECK(i.scale_length_m.z() == Approx(304.8));
    }
    THEN("at 100 m the ratios are (0.177 + 0.000823 h)^-0.4 and ^-1.2 with h in ft") {
      const double h_ft = 100.0 / 0.3048;
      const double base = 0.177 + 0.000823 * h_ft;
      const DrydenIntensity i = wind.intensity(100.0);
      CHECK(i.sigma_mps.x() == Approx(1.54 / std::pow(base, 0.4)));
      CHECK(i.scale_length_m.y() == Approx(h_ft / std::pow(base, 1.2) * 0.3048));
      CHECK(i.scale_length_m.z() == Approx(100.0));
    }
    THEN("altitudes outside 10..1000 ft are clamped") {
      CHECK(wind.intensity(0.0).scale_length_m.z() == Approx(3.048));
      CHECK(wind.intensity(5000.0).scale_length_m.z() == Approx(304.8));
    }
  }
}

SCENARIO("The SFDI discrete gust is a 1-cosine ramp over the distance flown", "[wind][gust]") {
  GIVEN("SFDI's gust (3.5, 3.5, 3.0) m/s over (120, 120, 80) m from 10 s, at 30 m/s") {
    WindModel wind(sfdi_gust_params());
    const double V = 30.0;
    const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    WHEN("it runs 20 s at 200 Hz") {
      bool zero_before = true;
      Eigen::Vector3d peak = Eigen::Vector3d::Zero();
      Eigen::Vector3d at_u_half, at_u_peak, at_w_peak_step, at_end;
      for (std::int64_t k = 0; k <= 4000; ++k) {
        const WindSample& s = wind.step(k, 100.0, V, q);
        if (k <= 2000) zero_before = zero_before && s.wind_N_mps == Eigen::Vector3d::Zero();
        peak = peak.cwiseMax(s.wind_N_mps);
        if (k == 2400) at_u_half = s.wind_N_mps;       // x = 60 m = d_u / 2
        if (k == 2800) at_u_peak = s.wind_N_mps;       // x = 120 m = d_u
        if (k == 2533) at_w_peak_step = s.wind_N_mps;  // x = 79.95 m, just short of d_w
        if (k == 4000) at_end = s.wind_N_mps;
      }
      THEN("it is exactly zero up to and at the start step") { CHECK(zero_before); }
      THEN("u, v reach half amplitude at d/2 and the amplitude at d (t = 10 + 120/30 s)") {
        CHECK(at_u_half.x() == Approx(1.75).epsilon(1e-9));
        CHECK(at_u_peak.x() == Approx(3.5).epsilon(1e-9));
        CHECK(at_u_peak.y() == Approx(3.5).epsilon(1e-9));
      }
      THEN("w follows A/2 (1 - cos(pi x / d)) and holds its amplitude after d") {
        const double x = V * 533 * 0.005;
        CHECK(at_w_peak_step.z() == Approx(1.5 * (1.0 - std::cos(kPi * x / 80.0))).epsilon(1e-9));
        CHECK(at_end.z() == 3.0);
      }
      THEN("the peaks are the paper's amplitudes and are held") {
        CHECK(peak.x() == Approx(3.5).epsilon(1e-12));
        CHECK(peak.y() == Approx(3.5).epsilon(1e-12));
        CHECK(peak.z() == Approx(3.0).epsilon(1e-12));
        CHECK(at_end == Eigen::Vector3d(3.5, 3.5, 3.0));
      }
    }
  }
  GIVEN("the same gust in body axes with the aircraft yawed 90 degrees") {
    WindModel wind(sfdi_gust_params());
    const Eigen::Quaterniond q = yaw_quaternion(0.5 * kPi);
    WindSample s;
    for (std::int64_t k = 0; k <= 4000; ++k) s = wind.step(k, 100.0, 30.0, q);
    THEN("body (3.5, 3.5, 3.0) is NED (-3.5, 3.5, 3.0)") {
      CHECK(s.wind_N_mps.x() == Approx(-3.5).epsilon(1e-12));
      CHECK(s.wind_N_mps.y() == Approx(3.5).epsilon(1e-12));
      CHECK(s.wind_N_mps.z() == Approx(3.0).epsilon(1e-12));
    }
  }
}

SCENARIO("A SMAC-style gust of 25 % of the cruise speed", "[wind][gust]") {
  GIVEN("SMAC-FDI's 30 m/s cruise and a full 1-cosine NED gust of 0.25 * 30 m/s over 60 m") {
    const double V = 30.0;
    WindParams p;
    p.constant_N_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
    GustParams g;
    g.amplitude_mps = Eigen::Vector3d(0.0, 0.25 * V, 0.0);  // crosswind
    g.length_m = Eigen::Vector3d(60.0, 60.0, 60.0);
    g.start_s = 2.0;
    g.frame = GustFrame::kNed;
    g.shape = GustShape::kFullCosine;
    p.gusts.push_back(g);
    WindModel wind(p);
    WHEN("it runs 10 s at 200 Hz") {
      double peak = 0.0;
      std::int64_t peak_step = -1;
      Eigen::Vector3d at_end;
      for (std::int64_t k = 0; k <= 2000; ++k) {
        const WindSample& s = wind.step(k, 100.0, V, yaw_quaternion(0.3));
        if (s.gust_N_mps.y() > peak) {
          peak = s.gust_N_mps.y();
          peak_step = k;
        }
        at_end = s.wind_N_mps;
      }
      THEN("the gust peaks at 7.5 m/s at x = d (t = 2 + 60/30 s) and returns to the constant") {
        CHECK(peak == Approx(7.5).epsilon(1e-12));
        CHECK(peak_step == 800);
        CHECK(at_end == p.constant_N_mps);
      }
    }
  }
}

SCENARIO("Bad inputs are reported and never poison the state", "[wind]") {
  GIVEN("a turbulent model") {
    WindModel wind(turbulent_params(5));
    wind.step(0, 100.0, 25.0, Eigen::Quaterniond::Identity());
    WHEN("a step has a NaN airspeed and a zero quaternion") {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const WindSample s = wind.step(1, nan, nan, Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0));
      const WindSample next = wind.step(2, 100.0, 25.0, Eigen::Quaterniond::Identity());
      THEN("the sample is flagged and finite, and the next one is valid again") {
        CHECK_FALSE(s.inputs_valid);
        CHECK(s.wind_N_mps.allFinite());
        CHECK(s.turbulence_rates_B_radps.allFinite());
        CHECK(next.inputs_valid);
        CHECK(next.wind_N_mps.allFinite());
      }
    }
  }
}

SCENARIO("Invalid parameters are refused with the field named", "[wind][validation]") {
  GIVEN("one bad field at a time") {
    WindParams p;
    p.gusts.resize(2);
    SECTION("dt_ns") {
      p.dt_ns = 0;
      CHECK_THROWS_WITH(WindModel(p),
                        Catch::Contains("WindParams.dt_ns") && Catch::Contains("got 0"));
    }
    SECTION("gust length") {
      p.gusts[1].length_m.y() = 0.0;
      CHECK_THROWS_WITH(WindModel(p), Catch::Contains("WindParams.gusts[1].length_m.y"));
    }
    SECTION("gust start") {
      p.gusts[0].start_s = -1.0;
      CHECK_THROWS_WITH(WindModel(p), Catch::Contains("WindParams.gusts[0].start_s"));
    }
    SECTION("wingspan") {
      p.dryden.wingspan_m = -2.0;
      CHECK_THROWS_WITH(WindModel(p), Catch::Contains("WindParams.dryden.wingspan_m") &&
                                          Catch::Contains("got -2"));
    }
    SECTION("scale length") {
      p.dryden.scale_length_m.z() = 0.0;
      CHECK_THROWS_WITH(WindModel(p), Catch::Contains("WindParams.dryden.scale_length_m.z"));
    }
    SECTION("W20") {
      p.dryden.wind_speed_20ft_mps = -1.0;
      CHECK_THROWS_WITH(WindModel(p), Catch::Contains("WindParams.dryden.wind_speed_20ft_mps"));
    }
    SECTION("constant wind") {
      p.constant_N_mps.x() = std::numeric_limits<double>::infinity();
      CHECK_THROWS_AS(WindModel(p), std::invalid_argument);
      CHECK_THROWS_WITH(WindModel(p), Catch::Contains("WindParams.constant_N_mps.x"));
    }
  }
}

// Timing, not a check: run with `test_wind "[.bench]"`.
TEST_CASE("WindModel step cost", "[.bench]") {
  WindModel wind(turbulent_params(1));
  const int n = 2'000'000;
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < n; ++k) {
    const double a = 50.0 + 1e-5 * static_cast<double>(k % 1000);
    const WindSample& s =
        wind.step(k, a, 25.0 + 1e-6 * static_cast<double>(k % 777), Eigen::Quaterniond::Identity());
    sink += s.wind_N_mps.x() + s.turbulence_rates_B_radps.y();
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
  std::printf("WindModel::step: %.1f ns per step (sink %g)\n", ns, sink);
  CHECK(std::isfinite(sink));
}
