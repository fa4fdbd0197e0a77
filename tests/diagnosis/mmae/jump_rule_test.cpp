// SPDX-License-Identifier: MIT
// The jump rule of FailureEkf (ours, diagnosis/mmae/failure_ekf.h) on scalar systems (its
// chi-square bound is tested in tests/numerics).
#include <cmath>

#include <catch2/catch.hpp>

#include "diagnosis/mmae/failure_ekf.h"
#include "numerics/chi_square.h"
#include "numerics/random.h"

using namespace fdisim::diagnosis;
using fdisim::numerics::chi_square_quantile_upper;
using fdisim::numerics::DiscreteModel;

namespace {

// x+ = 0.9 x + 0.1 theta, y = x + r: the actuator (its only input) locked at theta.
FailureEkf scalar_lock_ekf(int window_steps, double tail) {
  DiscreteModel d;
  d.Phi = Eigen::MatrixXd::Constant(1, 1, 0.9);
  d.Gamma = Eigen::MatrixXd::Constant(1, 1, 0.1);
  d.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  FailureEkf::Params p;
  p.Rv = Eigen::MatrixXd::Constant(1, 1, 0.0001);  // the locked input passes no noise
  p.Rr = Eigen::MatrixXd::Constant(1, 1, 0.0004);
  p.Sigma10 = Eigen::MatrixXd::Identity(1, 1);
  p.Sigma30 = 0.1;
  p.Qp = 1e-6;
  p.jump_window_steps = window_steps;
  p.jump_tail = tail;
  p.jump_qp = 10.0;
  return FailureEkf(FailureParameterModel(d, FailureParameterKind::actuator_position, 0), p);
}

// Runs the EKF on the locked truth with theta(k) from `theta_at`; returns nothing, the EKF
// keeps its state. x starts at the equilibrium of theta(0).
template <class ThetaAt, class Each>
void run(FailureEkf& ekf, int steps, fdisim::numerics::RandomStream& rng, double& x,
         const ThetaAt& theta_at, const Each& each) {
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(1);
  for (int k = 0; k < steps; ++k) {
    ekf.update(Eigen::VectorXd::Constant(1, x + 0.02 * rng.normal()), u);
    each(k);
    ekf.predict(u);
    x = 0.9 * x + 0.1 * theta_at(k);
  }
}

}  // namespace

TEST_CASE("Jump rule: a jump of the locked position is absorbed in a few steps") {
  fdisim::numerics::RandomStream rng(5);
  FailureEkf with = scalar_lock_ekf(5, 1e-3);
  FailureEkf without = scalar_lock_ekf(0, 1e-3);
  CHECK(std::isinf(without.jump_bound()));
  CHECK(with.jump_bound() == Approx(chi_square_quantile_upper(5.0, 1e-3)));
  for (FailureEkf* ekf : {&with, &without}) {
    fdisim::numerics::RandomStream noise(5);
    double x = 0.3;
    const auto constant = [](int) { return 0.3; };
    run(*ekf, 2000, noise, x, constant, [](int) {});
    REQUIRE(ekf->parameter() == Approx(0.3).margin(0.01));
    // theta jumps from 0.3 to 1.3; the rule fires within the window and the estimate follows.
    int first_trigger = -1, settled = -1;
    const auto jumped = [](int) { return 1.3; };
    run(*ekf, 60, noise, x, jumped, [&](int k) {
      if (ekf->jumped() && first_trigger < 0) first_trigger = k;
      if (settled < 0 && std::abs(ekf->parameter() - 1.3) < 0.05) settled = k;
    });
    if (ekf == &with) {
      INFO("first trigger " << first_trigger << ", settled " << settled);
      CHECK(first_trigger >= 0);
      CHECK(first_trigger <= 5);
      CHECK(settled >= 0);
      CHECK(settled <= 15);  // a few steps after the trigger
      CHECK(std::abs(ekf->parameter() - 1.3) < 0.02);
    } else {
      // Without the rule the random walk of Q_p = 1e-6 takes far longer.
      INFO("without the rule: estimate " << ekf->parameter() << " after 60 steps, settled "
                                         << settled);
      CHECK(ekf->jumps() == 0);
      CHECK(settled < 0);
    }
  }
}

TEST_CASE("Jump rule: a constant position is not inflated beyond the chi-square tail") {
  // The filter matches the truth, so its NIS is chi-square with 1 degree of freedom per step
  // and each window test passes its bound with the tail probability. With a one-step window
  // the trigger rate is the tail. With a longer window the exceedances of overlapping windows
  // come in clusters (one large NIS is in `window` consecutive sums) and a trigger restarts the
  // window, so a cluster triggers once: the rate lies between tail / window and tail.
  struct Case {
    int window;
    double tail;
    int steps;
  };
  for (const Case c : {Case{1, 0.01, 40000}, Case{5, 0.01, 40000}, Case{5, 1e-3, 40000}}) {
    fdisim::numerics::RandomStream rng(17);
    FailureEkf ekf = scalar_lock_ekf(c.window, c.tail);
    double x = 0.3;
    const auto constant = [](int) { return 0.3; };
    run(ekf, 2000, rng, x, constant, [](int) {});  // past the initial transient
    const long before = ekf.jumps();
    double sum = 0.0;
    run(ekf, c.steps, rng, x, constant, [&](int) { sum += std::abs(ekf.parameter() - 0.3); });
    const double rate = static_cast<double>(ekf.jumps() - before) / c.steps;
    INFO("window " << c.window << ", tail " << c.tail << ": trigger rate " << rate
                   << ", mean estimate error " << sum / c.steps);
    // Binomial: the expected count is tail x steps (400 or 40); 4 standard deviations.
    const double sd = std::sqrt(c.tail * c.steps) / c.steps;
    CHECK(rate < c.tail + 4.0 * sd);
    if (c.window == 1) {
      CHECK(rate > c.tail - 4.0 * sd);
    } else {
      CHECK(rate > c.tail / c.window);
    }
    // A false trigger costs a few steps of a wide estimate (the prior sd is sqrt(10) for one
    // step), not a lasting error.
    CHECK(sum / c.steps < 0.01);
  }
}
