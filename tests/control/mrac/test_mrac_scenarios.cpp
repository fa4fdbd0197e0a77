// SPDX-License-Identifier: MIT
// The MRAC inside the full simulation (tests/papers/rupp/mrac-*.yaml and
// deploy/scenarios/mrac-jam-mrac.yaml, through the harness):
// Rupp Figs. 11, 13, 15, 17 on the project's nonlinear Rupp aircraft, and the comparison with
// the plain autopilot through two elevator jams. Bounds: see the README "MRAC" section.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/harness/harness.h"
#include "components/assembly.h"
#include "components/block_params.h"
#include "control/mrac/matching.h"
#include "control/mrac/pitch_design.h"
#include "control/mrac/rupp_pitch_model.h"
#include "tests/support/scenario_files.h"

using fdisim::harness::Result;

namespace {

std::string scenario(const std::string& name) { return fdisim::testing::scenario_file(name); }

/// max |column| of table over rows with t_s in [from_s, to_s).
double max_abs(const fdisim::harness::Table& t, const std::string& column, double from_s,
               double to_s, double offset = 0.0) {
  const std::vector<double> ts = t.column("t_s");
  const std::vector<double> v = t.column(column);
  double m = 0.0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (ts[i] >= from_s && ts[i] < to_s) m = std::max(m, std::abs(v[i] - offset));
  }
  return m;
}

struct Errors {
  double initial, before, fail1, after1, fail2, after2;
};

Errors tracking(const std::string& name) {
  const Result r = fdisim::harness::run_scenario(scenario(name));
  const auto& t = r.signals.at("diagnosis_mrac");
  const Errors e{max_abs(t, "e", 1, 15),  max_abs(t, "e", 15, 20), max_abs(t, "e", 20, 25),
                 max_abs(t, "e", 25, 40), max_abs(t, "e", 40, 45), max_abs(t, "e", 45, 61)};
  std::printf(
      "%-12s max|y-y_m| [1,15) %.2e  [15,20) %.2e  [20,25) %.2e  [25,40) %.2e  [40,45) %.2e  "
      "[45,60] %.2e rad\n",
      name.c_str(), e.initial, e.before, e.fail1, e.after1, e.fail2, e.after2);
  return e;
}

constexpr double kA = 0.0873;  // rad, the reference amplitude

}  // namespace

// Bounds, as fractions of the 0.0873 rad reference amplitude A. Rupp's nonlinear runs are
// noise-free, so are these. From 5 s after each failure (after the transient) the tracking
// error must be below 0.01 A (0.05 deg, a sixth of the attitude sensor's 0.3 deg noise) for the
// steps, 0.02 A for the sine (the sine keeps moving the elevators, so the locked ones keep
// adding a bias the parameters must follow). Before the first failure the +50 % initial
// parameter error must show (> 0.05 A during the step) and be adapted away by 15-20 s.
void check_step(const Errors& e) {
  CHECK(e.initial > 0.05 * kA);
  CHECK(e.before < 0.01 * kA);
  CHECK(e.after1 < 0.01 * kA);
  CHECK(e.after2 < 0.01 * kA);
}

TEST_CASE("mrac-fig11: step, Gamma 0.05, Lambda s+1, +50% theta(0), two lock-in-place failures") {
  check_step(tracking("mrac-fig11"));
}

TEST_CASE("mrac-fig13: step, Gamma 0.15, Lambda s+1, +50% theta(0), two lock-in-place failures") {
  check_step(tracking("mrac-fig13"));
}

TEST_CASE("mrac-fig15: step, Gamma 0.2, Lambda s+10, +50% theta(0), two lock-in-place failures") {
  check_step(tracking("mrac-fig15"));
}

TEST_CASE("mrac-fig17: 0.0873 sin(0.1 t), Gamma 0.2, Lambda s+10, +50% theta(0), two failures") {
  const Errors e = tracking("mrac-fig17");
  CHECK(e.after1 < 0.02 * kA);
  CHECK(e.after2 < 0.02 * kA);
}

TEST_CASE("full simulation: MRAC holds pitch through two elevator jams better than the autopilot") {
  double rms[2] = {0.0, 0.0}, peak[2] = {0.0, 0.0};
  const char* names[2] = {"mrac-jam-mrac", "mrac-jam-autopilot"};
  for (int i = 0; i < 2; ++i) {
    const Result r = fdisim::harness::run_scenario(scenario(names[i]));
    const auto& t = r.signals.at("aircraft_state");
    const std::vector<double> ts = t.column("t_s");
    const std::vector<double> pitch = t.column("pitch_rad");
    double sum = 0.0;
    int n = 0;
    for (std::size_t j = 0; j < ts.size(); ++j) {
      if (ts[j] < 20.0) continue;
      const double d = pitch[j] - pitch[0];  // deviation from the trim pitch
      sum += d * d;
      ++n;
      peak[i] = std::max(peak[i], std::abs(d));
    }
    rms[i] = std::sqrt(sum / n);
    std::printf("%-20s pitch deviation from trim over [20, 60] s: rms %.5f rad, max %.5f rad\n",
                names[i], rms[i], peak[i]);
  }
  CHECK(rms[0] < rms[1]);
  CHECK(peak[0] < peak[1]);
  CHECK(peak[0] < 0.02);  // rad, about 1.1 deg with 0.3 deg attitude noise in the loop
}

TEST_CASE("design from the project's Rupp aircraft at the scenario's trim (vs Rupp Eq. 2.63)") {
  using namespace fdisim::control::mrac;
  const fdisim::config::Scenario s = fdisim::config::load_scenario(scenario("mrac-fig15"));
  const fdisim::model::TrimPoint trim = fdisim::setup::trim_for(s);
  const PitchDesign d = design_pitch_mrac(fdisim::model::AircraftModel(s.aircraft), trim,
                                          {fdisim::assembly::mrac_surfaces(s), {-1.0}, {-10.0}, 2});
  const RuppPitchModel rupp = rupp_pitch_model();
  std::printf("project A (x = theta q u w):\n");
  for (int i = 0; i < 4; ++i) {
    std::printf("  %11.6g %11.6g %11.6g %11.6g   | Rupp %11.6g %11.6g %11.6g %11.6g\n",
                d.four_state.A(i, 0), d.four_state.A(i, 1), d.four_state.A(i, 2),
                d.four_state.A(i, 3), rupp.A(i, 0), rupp.A(i, 1), rupp.A(i, 2), rupp.A(i, 3));
  }
  std::printf("project B row q: %g %g %g | Rupp %g %g %g\n", d.four_state.B(1, 0),
              d.four_state.B(1, 1), d.four_state.B(1, 2), rupp.B(1, 0), rupp.B(1, 1), rupp.B(1, 2));
  std::printf("Hankel singular values: %g %g %g %g (Rupp Eq. 2.68: 80.2546 0.9739 0.0125 0.0041)\n",
              d.hankel_singular_values(0), d.hankel_singular_values(1), d.hankel_singular_values(2),
              d.hankel_singular_values(3));
  std::printf(
      "reduced plant: (%g s + %g) / (s^2 + %g s + %g) (Rupp Eq. 2.69 x 3: 4.557 s + 0.6969 / s^2 + "
      "0.1523 s + 0.002546)\n",
      d.design_tf.num.coefficients().size() > 1 ? d.design_tf.num.coefficients()[1] : 0.0,
      d.design_tf.num.coefficients()[0], d.design_tf.den.coefficients()[1],
      d.design_tf.den.coefficients()[0]);
  std::printf("theta* = %g %g %g k* = %g (Rupp Eq. 2.74: 9.84704 21.6123 -2.38063 0.21946)\n",
              d.matching.theta1(0), d.matching.theta2(0), d.matching.theta0, d.matching.k);
  // The three group columns are proportional to the efficiencies 1 : 0.9 : 1.1 (Eq. 2.61).
  CHECK(d.four_state.B(1, 1) / d.four_state.B(1, 0) == Approx(0.9).epsilon(1e-6));
  CHECK(d.four_state.B(1, 2) / d.four_state.B(1, 0) == Approx(1.1).epsilon(1e-6));
  CHECK(d.matching.relative_residual < 1e-9);
  // Our aircraft is Rupp's (deploy/aircraft/rupp.yaml, Appendix A.2) at the trim of Eq. 2.60:
  // measured agreement with the printed Eq. 2.63 is better than 0.03 % per entry; 0.1 % asserted.
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      CHECK(d.four_state.A(i, j) == Approx(rupp.A(i, j)).epsilon(1e-3).margin(1e-12));
    }
    for (int j = 0; j < 3; ++j)
      CHECK(d.four_state.B(i, j) == Approx(rupp.B(i, j)).epsilon(1e-3).margin(1e-12));
  }
  // And the matching parameters of the design from it are those of Rupp Eq. 2.74 within 0.1 %.
  CHECK(d.matching.theta1(0) == Approx(9.84704).epsilon(1e-3));
  CHECK(d.matching.theta2(0) == Approx(21.6123).epsilon(1e-3));
  CHECK(d.matching.theta0 == Approx(-2.38063).epsilon(1e-3));
  CHECK(d.matching.k == Approx(0.21946).epsilon(1e-3));
  CHECK(is_hurwitz(d.design_tf.num));  // minimum phase: the MRAC's condition
}

// The projection box (control/mrac/pitch_design.h), a derived formula: with margin 0 it is
// exactly the set theta*(c) moves in, c in [c_min, 1]; checked against matching solves of the
// design plant with its gain scaled by c (the group with all but its weakest surface failed,
// and one in between).
TEST_CASE("projection box: the matching parameters of every remaining group gain lie in it") {
  using namespace fdisim::control::mrac;
  const fdisim::config::Scenario s = fdisim::config::load_scenario(scenario("mrac-fig15"));
  const fdisim::model::TrimPoint trim = fdisim::setup::trim_for(s);
  const PitchDesign d = design_pitch_mrac(fdisim::model::AircraftModel(s.aircraft), trim,
                                          {fdisim::assembly::mrac_surfaces(s), {-1.0}, {-10.0}, 2});
  const ProjectionBox box = projection_box(d, 0.0, 0.4);
  // The weakest surface is elevator2 (efficiency 0.9 of 1.0 + 0.9 + 1.1).
  CHECK(box.c_min == Approx(0.9 / 3.0).epsilon(1e-6));
  for (double c : {box.c_min, 0.5, 1.0}) {
    MatchingProblem scaled = d.problem;
    scaled.plant.num = d.problem.plant.num * c;
    const Eigen::VectorXd t = solve_matching(scaled).theta();
    for (int i = 0; i < 4; ++i) {  // theta1, theta2, theta0, k
      CHECK(t(i) >= box.theta_min(i) - 1e-9 * std::abs(t(i)));
      CHECK(t(i) <= box.theta_max(i) + 1e-9 * std::abs(t(i)));
    }
  }
  // theta1 does not move with the gain: the box is a point at margin 0, and at margin m it is
  // theta1* +- m z0 (Z_p = s + z0), so that the controller's pole -(10 - theta1) stays stable.
  CHECK(box.theta_min(0) == Approx(d.matching.theta1(0)));
  const ProjectionBox wide = projection_box(d, 0.5, 0.4);
  const double z0 = d.problem.plant.num.monic().coeff(0);
  CHECK(wide.theta_max(0) - d.matching.theta1(0) == Approx(0.5 * z0));
  CHECK(10.0 - wide.theta_max(0) > 0.0);
  // theta4: (1 + m) (1 - c_min) / c_min times the travel.
  CHECK(wide.theta_max(4) == Approx(1.5 * (1.0 - 0.3) / 0.3 * 0.4).epsilon(1e-6));
  CHECK(wide.theta_min(4) == -wide.theta_max(4));
  CHECK_THROWS_AS(projection_box(d, 1.0, 0.4), std::invalid_argument);
}

// Issue 23: elevator3 failing first, then elevator1, leaves elevator2 (0.9 of 3.0). With the
// thesis's law and its +50 % initial error (mrac-fig17-order31, Rupp's sine) the loop diverges;
// the robust default's projection holds it (docs/schemes/mrac.md, Why that order diverged).
TEST_CASE(
    "order elevator3 then elevator1: the thesis's law loses the aircraft, the robust one holds") {
  const Result thesis = fdisim::harness::run_scenario(scenario("mrac-fig17-order31"));
  const Result robust = fdisim::harness::run_scenario(scenario("mrac-fig17-order31-robust"));
  const double lost = max_abs(thesis.signals.at("diagnosis_mrac"), "e", 60, 121);
  const double held = max_abs(robust.signals.at("diagnosis_mrac"), "e", 45, 121);
  std::printf("order 3 then 1: max|e| after 60 s thesis %.3g rad, after 45 s robust %.3g rad\n",
              lost, held);
  CHECK(lost > 0.1);  // loss of control (the report's |e| >= 0.1 rad)
  CHECK(held < 0.02 * kA);
}
