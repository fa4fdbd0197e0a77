// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "diagnosis/smac_fdi/excitation_generator.h"

using fdisim::diagnosis::smac_fdi::ExcitationGenerator;

SCENARIO("The ESG gives A sin(omega t) on the selected surface (Eq. 14, Remark 2)") {
  ExcitationGenerator esg(ExcitationGenerator::Params{});
  const double A = 2.0 * 3.14159265358979323846 / 180.0;
  CHECK(esg.step({-1}).surface == -1);
  for (int n = 0; n < 60; ++n) {
    const auto o = esg.step({2});
    CHECK(o.surface == 2);
    CHECK(o.excitation_rad ==
          Approx(A * std::sin(2.0 * 3.14159265358979323846 * n * 0.02)).margin(1e-15));
    // The phase the coherent AHE demodulates with is the one delta_s was made from.
    CHECK(o.phase_rad == Approx(2.0 * 3.14159265358979323846 * n * 0.02).margin(1e-15));
    CHECK(o.excitation_rad == A * std::sin(o.phase_rad));
  }
  WHEN("another surface is selected, its excitation starts at zero phase") {
    const auto o = esg.step({4});
    CHECK(o.surface == 4);
    CHECK(o.excitation_rad == 0.0);
    CHECK(esg.step({4}).excitation_rad ==
          Approx(A * std::sin(2.0 * 3.14159265358979323846 * 0.02)));
  }
  WHEN("none is selected") {
    const auto o = esg.step({-1});
    CHECK(o.surface == -1);
    CHECK(o.excitation_rad == 0.0);
  }
}

SCENARIO("The ESG's per-surface frequency option (not in the paper)") {
  const double pi = 3.14159265358979323846, A = 2.0 * pi / 180.0;
  ExcitationGenerator::Params p;
  p.surface_omega_radps = {0.0, 0.0, 0.0, 0.0, 4.0 * pi};  // the rudder (4) at 2 Hz
  ExcitationGenerator esg(p);
  CHECK(esg.omega_of(0) == 2.0 * pi);
  CHECK(esg.omega_of(4) == 4.0 * pi);
  CHECK(esg.omega_of(7) == 2.0 * pi);  // past the end: omega_radps
  for (int n = 0; n < 30; ++n) {
    CHECK(esg.step({4}).excitation_rad == Approx(A * std::sin(4.0 * pi * n * 0.02)).margin(1e-15));
  }
  for (int n = 0; n < 30; ++n) {
    CHECK(esg.step({1}).excitation_rad == Approx(A * std::sin(2.0 * pi * n * 0.02)).margin(1e-15));
  }
  p.surface_omega_radps = {-1.0};
  CHECK_THROWS_AS(ExcitationGenerator(p), std::invalid_argument);
}

SCENARIO("The ESG's amplitude follows the dynamic pressure (option, robust preset)") {
  const double pi = 3.14159265358979323846, A = 2.0 * pi / 180.0;
  ExcitationGenerator::Params p;
  p.qbar_reference_mps = 30.0;
  p.max_amplitude_scale = 1.5;
  auto amplitude_at = [&](double v) {
    ExcitationGenerator esg(p);
    return esg.step({1, v}).amplitude_rad;
  };
  CHECK(amplitude_at(30.0) == Approx(A));
  CHECK(amplitude_at(36.0) == Approx(A));                         // never under A
  CHECK(amplitude_at(30.0 / std::sqrt(1.2)) == Approx(1.2 * A));  // (V_ref / V)^2
  CHECK(amplitude_at(10.0) == Approx(1.5 * A));                   // clamped
  CHECK(amplitude_at(0.0) == Approx(A));                          // no airspeed: A
  p.qbar_reference_mps = 0.0;
  CHECK(amplitude_at(10.0) == Approx(A));  // off
  p.max_amplitude_scale = 0.5;
  CHECK_THROWS_AS(ExcitationGenerator(p), std::invalid_argument);
}
