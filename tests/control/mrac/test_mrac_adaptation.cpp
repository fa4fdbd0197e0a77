// SPDX-License-Identifier: MIT
// One step of the control law (Rupp Eq. 2.19) and of the adaptation laws (Lemma 1 for an SPR
// reference model; Eq. 2.51, 2.56, 2.57, 2.59 otherwise), against hand computation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "control/mrac/mrac.h"

using namespace fdisim::control::mrac;

namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

Mrac::Params spr_params() {
  Mrac::Params p;
  p.Lambda = Polynomial::from_real_roots({-10});
  p.P_m = Polynomial::from_real_roots({-1});
  p.theta_initial = vec({1.0, 2.0, -0.5, 0.2, 0.01});
  p.Gamma_diag = vec({0.2, 0.3, 0.4, 0.5, 0.6});
  p.dt_s = 0.005;
  return p;
}

}  // namespace

SCENARIO("SPR reference model: control law and one adaptation step") {
  GIVEN("an MRAC with Gm = 1/(s+1), Lambda = s+10") {
    Mrac mrac(spr_params());
    const Mrac::Params& p = mrac.params();
    REQUIRE_FALSE(mrac.uses_extended_error());
    WHEN("two steps run") {
      const Mrac::Output o0 = mrac.step({0.3, 0.1});
      const Mrac::Output o1 = mrac.step({0.3, 0.12});
      THEN("step 0 uses only y, r and 1 (the filters start at rest)") {
        CHECK(o0.omega == vec({0.0, 0.0, 0.1, 0.3, 1.0}));
        CHECK(o0.v0 == Approx(-0.5 * 0.1 + 0.2 * 0.3 + 0.01));
        CHECK(o0.y_m == 0.0);
        CHECK(o0.e == Approx(0.1));
      }
      THEN("step 1 sees the filtered past and the adapted theta = theta - dt Gamma omega e") {
        const Eigen::VectorXd theta1 =
            p.theta_initial - p.dt_s * p.Gamma_diag.cwiseProduct(o0.omega) * o0.e;
        CHECK((o1.theta - theta1).norm() < 1e-15);
        const double b_asg = (1.0 - std::exp(-10.0 * p.dt_s)) / 10.0;  // ZOH of 1/(s+10)
        const double b_m = 1.0 - std::exp(-p.dt_s);                    // ZOH of 1/(s+1)
        CHECK(o1.omega(0) == Approx(b_asg * o0.v0).epsilon(1e-12));
        CHECK(o1.omega(1) == Approx(b_asg * 0.1).epsilon(1e-12));
        CHECK(o1.y_m == Approx(b_m * 0.3).epsilon(1e-12));
        CHECK(o1.v0 == Approx(theta1.dot(o1.omega)).epsilon(1e-14));
        const Eigen::VectorXd theta2 = theta1 - p.dt_s * p.Gamma_diag.cwiseProduct(o1.omega) * o1.e;
        CHECK((mrac.theta() - theta2).norm() < 1e-15);
      }
    }
    WHEN("the plant's high-frequency gain is negative") {
      Mrac::Params q = spr_params();
      q.sign_kp = -1.0;
      Mrac neg(q);
      neg.step({0.3, 0.1});
      mrac.step({0.3, 0.1});
      THEN("the parameters move the other way") {
        CHECK(((neg.theta() - q.theta_initial) + (mrac.theta() - q.theta_initial)).norm() < 1e-15);
        CHECK((mrac.theta() - q.theta_initial).norm() > 0.0);
      }
    }
  }
}

SCENARIO("Non-SPR reference model: extended error and normalised law (Eq. 2.51-2.59)") {
  GIVEN("an MRAC with Gm = 1/((s+1)(s+3)), Lambda = s+2") {
    Mrac::Params p = spr_params();
    p.Lambda = Polynomial::from_real_roots({-2});
    p.P_m = Polynomial::from_real_roots({-1, -3});
    p.gamma = 0.7;
    Mrac mrac(p);
    REQUIRE(mrac.uses_extended_error());
    CHECK(mrac.k1() == Approx(1.0 / 0.2));
    // Independent copies of the filters (tested on their own) for the expected signals.
    ZohFilterBank zeta(p.P_m, 5, p.dt_s), gm_v0(p.P_m, 1, p.dt_s);
    Eigen::VectorXd theta = p.theta_initial;
    double k1 = 1.0 / 0.2;
    const double r_in[] = {0.3, 0.3, 0.2}, y_in[] = {0.1, 0.15, 0.05};
    for (int k = 0; k < 3; ++k) {
      const Mrac::Output o = mrac.step({r_in[k], y_in[k]});
      INFO("step " << k);
      REQUIRE((o.theta - theta).norm() < 1e-14);
      CHECK(o.omega(3) == 3.0 * r_in[k]);  // prefilter P_m(0) = 3: unit DC gain from r to y_m
      const Eigen::VectorXd z = zeta.first_row();
      const double e2 = theta.dot(z) - gm_v0.first_row()(0);  // Eq. 2.57
      const double eps = o.e + k1 * e2;                       // Eq. 2.51
      const double m2 = 1.0 + z.squaredNorm() + e2 * e2;
      CHECK(o.e2 == Approx(e2).margin(1e-15));
      CHECK(o.epsilon == Approx(eps).margin(1e-15));
      if (k == 2) CHECK(std::abs(o.e2) > 0.0);  // theta has moved, so e2 is no longer zero
      theta -= p.dt_s * p.Gamma_diag.cwiseProduct(z) * eps / m2;  // Eq. 2.59
      k1 -= p.dt_s * p.gamma * e2 * eps / m2;
      zeta.advance(o.omega);
      gm_v0.advance(o.v0);
    }
    CHECK((mrac.theta() - theta).norm() < 1e-14);
    CHECK(mrac.k1() == Approx(k1).epsilon(1e-14));
  }
}

TEST_CASE("Mrac without adaptation keeps theta; bad input is reported, not used") {
  Mrac::Params p = spr_params();
  p.adapt = false;
  Mrac fixed(p);
  for (int k = 0; k < 10; ++k) fixed.step({0.3, 0.1 * k});
  CHECK(fixed.theta() == p.theta_initial);

  Mrac mrac(spr_params());
  const Mrac::Output first = mrac.step({0.3, 0.1});
  const Eigen::VectorXd theta = mrac.theta();
  const Mrac::Output bad = mrac.step({0.3, std::numeric_limits<double>::quiet_NaN()});
  CHECK_FALSE(bad.valid);
  CHECK(bad.v0 == first.v0);
  CHECK(mrac.theta() == theta);
  CHECK(mrac.asg_y().states()(0, 0) == Approx((1.0 - std::exp(-0.05)) / 10.0 * 0.1));
}

TEST_CASE("Mrac::Params are validated, naming the field") {
  Mrac::Params p = spr_params();
  p.theta_initial = vec({1.0, 2.0});
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("theta_initial: expected 5"));
  p = spr_params();
  p.Gamma_diag(2) = -1.0;
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("Gamma_diag"));
  p = spr_params();
  p.P_m = Polynomial::from_real_roots({-1, -2});
  p.law = AdaptationLaw::kSpr;
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("law: kSpr"));
  p = spr_params();
  p.Lambda = Polynomial::from_real_roots({1});
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("Lambda"));
  p = spr_params();
  p.sign_kp = 0.5;
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("sign_kp"));
}

TEST_CASE("Mrac signal names match the recorded values") {
  Mrac mrac(spr_params());
  const Mrac::Output o = mrac.step({0.1, 0.0});
  const auto names = mrac.signal_names();
  const auto values = mrac.signal_values(o);
  REQUIRE(names.size() == values.size());
  CHECK(names.size() == 1 + 5 + 5);
  CHECK(names[1] == "theta_1_0");
  CHECK(names[4] == "k");
  CHECK(values[4] == 0.2);
  CHECK(names.back() == "k1");
}

// The robust modifications (Ioannou & Sun 1996, Sec. 8.5), one block at a time.
TEST_CASE("Projection: theta(0) and every step are clamped into the box") {
  Mrac::Params p = spr_params();
  p.theta_min = vec({0.0, 1.9, -1.0, 0.1, -0.001});
  p.theta_max = vec({0.5, 2.1, 0.0, 0.3, 0.001});
  Mrac mrac(p);
  // theta_initial {1, 2, -0.5, 0.2, 0.01}: its first and last entries lie outside.
  CHECK((mrac.theta() - vec({0.5, 2.0, -0.5, 0.2, 0.001})).norm() < 1e-15);
  // A large positive error drives theta4 down (theta4' = -Gamma4 e): it stops at the bound.
  for (int k = 0; k < 2000; ++k) mrac.step({0.0, 1.0});
  CHECK(mrac.theta()(4) == -0.001);
  CHECK(mrac.theta()(2) >= -1.0);
  CHECK(mrac.projected_steps() > 0);
  // Without a box nothing is clamped.
  Mrac free(spr_params());
  for (int k = 0; k < 2000; ++k) free.step({0.0, 1.0});
  CHECK(free.theta()(4) < -0.001);
  CHECK(free.projected_steps() == 0);
}

TEST_CASE("Dead zone: no adaptation while |e| <= dead_zone") {
  Mrac::Params p = spr_params();
  p.dead_zone = 0.05;
  Mrac mrac(p);
  mrac.step({0.0, 0.04});  // e = 0.04: inside
  CHECK(mrac.theta() == p.theta_initial);
  const Mrac::Output o = mrac.step({0.0, 0.2});  // outside: the plain law's step
  const Eigen::VectorXd expected =
      p.theta_initial - p.dt_s * p.Gamma_diag.cwiseProduct(o.omega) * o.e;
  CHECK((mrac.theta() - expected).norm() < 1e-15);
}

TEST_CASE("sigma-modification: theta leaks towards theta_ref at sigma Gamma") {
  Mrac::Params p = spr_params();
  p.sigma = 0.5;
  p.theta_ref = vec({0.0, 0.0, 0.0, 0.2, 0.0});
  Mrac mrac(p);
  mrac.step({0.0, 0.0});  // at rest: e = 0, only the leakage acts
  const Eigen::VectorXd expected =
      p.theta_initial - p.dt_s * p.sigma * p.Gamma_diag.cwiseProduct(p.theta_initial - p.theta_ref);
  CHECK((mrac.theta() - expected).norm() < 1e-15);
}

TEST_CASE("Robust parameters are validated, naming the field") {
  Mrac::Params p = spr_params();
  p.dead_zone = -1.0;
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("dead_zone"));
  p = spr_params();
  p.sigma = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("sigma"));
  p = spr_params();
  p.theta_min = vec({0, 0, 0, 0, 0});
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("theta_min, theta_max"));
  p.theta_max = vec({1, 1, -1, 1, 1});  // min > max in one entry
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("theta_min <= theta_max"));
  p = spr_params();
  p.theta_ref = vec({1, 2});
  CHECK_THROWS_WITH(Mrac(p), Catch::Contains("theta_ref"));
}
