// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "model/dryden_filter.h"

using namespace fdisim::model;

namespace {
// Closed forms in long double: the reference where they do not cancel badly.
long double j0_ref(long double x) { return (1.0L - std::exp(-x)) / x; }
long double j1_ref(long double x) { return (1.0L - std::exp(-x) * (1.0L + x)) / (x * x); }
long double j2_ref(long double x) {
  return (2.0L - std::exp(-x) * (2.0L + 2.0L * x + x * x)) / (x * x * x);
}
}  // namespace

SCENARIO("The exponential moments behind Q_d are accurate on both sides of the switch",
         "[wind][dryden]") {
  GIVEN("x on either side of 1, where the series hands over to the closed form") {
    for (const double x : {0.3, 0.999999, 1.0, 2.5}) {
      const ExpMoments j = exp_moments(x);
      THEN("J_0, J_1, J_2 agree with the long-double closed forms at x = " << x) {
        CHECK(j.j0 == Approx(static_cast<double>(j0_ref(x))).epsilon(1e-13));
        CHECK(j.j1 == Approx(static_cast<double>(j1_ref(x))).epsilon(1e-12));
        CHECK(j.j2 == Approx(static_cast<double>(j2_ref(x))).epsilon(1e-11));
      }
    }
  }
  GIVEN("x -> 0") {
    const ExpMoments j = exp_moments(0.0);
    THEN("the moments are 1, 1/2, 1/3") {
      CHECK(j.j0 == 1.0);
      CHECK(j.j1 == 0.5);
      CHECK(j.j2 == Approx(1.0 / 3.0).epsilon(1e-15));
    }
  }
}

SCENARIO("A frozen field does not move", "[wind][dryden]") {
  GIVEN("filters started from a stationary draw") {
    DrydenFirstOrder u;
    DrydenSecondOrder w;
    LaggedDerivative d;
    u.reset(0.7);
    w.reset(-0.4, 1.3);
    d.reset(w.output());
    WHEN("they advance by zero distance") {
      const double y_u = u.step(0.0, 2.0);
      const double y_w = w.step(0.0, 2.0, -2.0);
      const double q = d.step(y_w, 0.0, 0.5);
      THEN("outputs are unchanged and the derivative is zero") {
        CHECK(y_u == 0.7);
        CHECK(y_w == w.output());
        CHECK(q == 0.0);
      }
    }
  }
}
