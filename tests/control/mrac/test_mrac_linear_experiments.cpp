// SPDX-License-Identifier: MIT
// Rupp Fig. 7 on the linear pitch model (Eq. 2.63): three elevators (efficiencies 1, 0.9,
// 1.1), equal actuation by the MRAC, elevator 1 locks at 20 s, elevator 2 at 40 s, pitch
// attitude step of 0.0873 rad (5 deg) at 1 s; plus the reduced-order design (Eq. 2.73, 2.75)
// with +50% initial parameter error and with the 0.0873 sin(0.1 t) reference, on the same
// linear model. Step 5 ms (the coordinator's 200 Hz base rate).
//
// Bounds, as fractions of the 0.0873 rad reference amplitude A:
//  - after a lock at the elevator's current position (Eq. 2.2 with u_bar = u(t_j)) the bias
//    is only the later drift of v0, and tracking must stay at the discretisation level:
//    1e-4 A (0.0005 deg) from 5 s after each failure;
//  - after a jam at an offset of +-2 deg the transient must stay within 0.1 A and tracking
//    must be back within 0.01 A (0.05 deg, below an attitude sensor's noise) 5 s after each
//    failure for the full design, 10 s for the slower reduced design.
#include <catch2/catch.hpp>

#include <cstdio>

#include "control/mrac/balanced_truncation.h"
#include "control/mrac/matching.h"
#include "tests/control/mrac/linear_pitch_experiment.h"

using namespace fdisim::control::mrac;
using fdisim::testing::LockFailure;
using fdisim::testing::PitchTrace;
using fdisim::testing::run_linear_pitch;

namespace {

constexpr double kDt = 0.005;
constexpr double kA = 0.0873;           // rad
constexpr std::int64_t kSteps = 12000;  // 60 s
constexpr std::int64_t kFail1 = 4000;   // 20 s
constexpr std::int64_t kFail2 = 8000;   // 40 s
constexpr double kJam_rad = 0.0349;     // 2 deg

double step_ref(std::int64_t k) { return k >= 200 ? kA : 0.0; }
double sine_ref(std::int64_t k) { return kA * std::sin(0.1 * kDt * static_cast<double>(k)); }

const std::vector<LockFailure> kInPlace{{0, kFail1}, {1, kFail2}};
const std::vector<LockFailure> kJams{{0, kFail1, kJam_rad}, {1, kFail2, -kJam_rad}};

/// Eq. 2.65-2.66: full plant, Gm = 1/(s+50)^2, Lambda = (s+10)^3, Gamma = 0.1 I, gamma = 1.
Mrac full_design(bool adapt) {
  const MatchingProblem pb{to_transfer_function(rupp_equal_actuation_plant()),
                           Polynomial::from_real_roots({-50, -50}),
                           Polynomial::from_real_roots({-10, -10, -10})};
  Mrac::Params p;
  p.Lambda = pb.Lambda;
  p.P_m = pb.P_m;
  p.theta_initial = solve_matching(pb).theta();
  // Eq. 2.65 lists eight 0.1 entries for the nine parameters; all nine get 0.1.
  p.Gamma_diag = Eigen::VectorXd::Constant(9, 0.1);
  p.gamma = 1.0;
  p.adapt = adapt;
  p.dt_s = kDt;
  return Mrac(p);
}

/// Eq. 2.73-2.75: reduced plant (balanced truncation), Gm = 1/(s+1), Lambda = s+10, Gamma = 0.2 I.
Mrac reduced_design(double initial_factor) {
  const BalancedTruncation bt = balanced_truncation(rupp_three_elevator_plant(), 2);
  StateSpace red = bt.reduced;
  red.B = bt.reduced.B.rowwise().sum();
  const MatchingProblem pb{to_transfer_function(red), Polynomial::from_real_roots({-1}),
                           Polynomial::from_real_roots({-10})};
  Mrac::Params p;
  p.Lambda = pb.Lambda;
  p.P_m = pb.P_m;
  p.theta_initial = solve_matching(pb).theta() * initial_factor;
  p.Gamma_diag = Eigen::VectorXd::Constant(5, 0.2);
  p.dt_s = kDt;
  return Mrac(p);
}

void print(const char* label, const PitchTrace& t) {
  std::printf(
      "%-44s max|y-ym| [1.5,20) %.2e  [20,25) %.2e  [25,40) %.2e  [40,45) %.2e  "
      "[45,60] %.2e  [55,60] %.2e rad\n",
      label, t.max_abs_error(1.5, 20), t.max_abs_error(20, 25), t.max_abs_error(25, 40),
      t.max_abs_error(40, 45), t.max_abs_error(45, 61), t.max_abs_error(55, 61));
}

}  // namespace

TEST_CASE("Fig. 7: full design, elevators lock in place at 20 s and 40 s") {
  Mrac adaptive = full_design(true);
  Mrac fixed = full_design(false);
  const PitchTrace a = run_linear_pitch(adaptive, kSteps, step_ref, kInPlace);
  const PitchTrace f = run_linear_pitch(fixed, kSteps, step_ref, kInPlace);
  print("Fig7 lock-in-place, adaptive", a);
  print("Fig7 lock-in-place, fixed theta*", f);
  CHECK(a.y[3000] == Approx(kA).epsilon(1e-3));  // the step is followed
  CHECK(a.max_abs_error(1.5, 20) < 5e-3 * kA);   // the held-command mismatch at the step
  CHECK(a.max_abs_error(25, 40) < 1e-4 * kA);
  CHECK(a.max_abs_error(45, 61) < 1e-4 * kA);
  // theta4 and the rest adapt away the residual bias that the fixed theta* leaves.
  CHECK(a.max_abs_error(55, 61) < 0.1 * f.max_abs_error(55, 61));
}

TEST_CASE("Fig. 7: full design, elevators jam 2 deg off their position at 20 s and 40 s") {
  Mrac adaptive = full_design(true);
  Mrac fixed = full_design(false);
  const PitchTrace a = run_linear_pitch(adaptive, kSteps, step_ref, kJams);
  const PitchTrace f = run_linear_pitch(fixed, kSteps, step_ref, kJams);
  print("Fig7 jam +-2 deg, adaptive", a);
  print("Fig7 jam +-2 deg, fixed theta*", f);
  CHECK(a.max_abs_error(20, 25) > 0.01 * kA);  // the jam does disturb the attitude
  CHECK(a.max_abs_error(20, 25) < 0.1 * kA);
  CHECK(a.max_abs_error(40, 45) < 0.1 * kA);
  CHECK(a.max_abs_error(25, 40) < 0.01 * kA);
  CHECK(a.max_abs_error(45, 61) < 0.01 * kA);
  CHECK(a.max_abs_error(55, 61) < 0.1 * f.max_abs_error(55, 61));
}

TEST_CASE("Reduced design (Eq. 2.73-2.75), +50% initial parameter error, step, jams") {
  Mrac mrac = reduced_design(1.5);
  const PitchTrace t = run_linear_pitch(mrac, kSteps, step_ref, kJams);
  print("reduced, +50% theta(0), jam +-2 deg", t);
  CHECK(t.max_abs_error(1.5, 20) > 0.05 * kA);  // the initial error shows
  CHECK(t.max_abs_error(15, 20) < 0.01 * kA);   // and is adapted away before the failure
  CHECK(t.max_abs_error(20, 25) < 0.5 * kA);
  CHECK(t.max_abs_error(40, 45) < 0.5 * kA);
  CHECK(t.max_abs_error(30, 40) < 0.01 * kA);
  CHECK(t.max_abs_error(50, 61) < 0.01 * kA);
}

TEST_CASE("Reduced design (Eq. 2.73-2.75), 0.0873 sin(0.1 t) reference, lock in place") {
  Mrac mrac = reduced_design(1.0);
  const PitchTrace t = run_linear_pitch(mrac, kSteps, sine_ref, kInPlace);
  print("reduced, sine reference, lock in place", t);
  CHECK(t.max_abs_error(25, 40) < 0.01 * kA);
  CHECK(t.max_abs_error(45, 61) < 0.01 * kA);
}
