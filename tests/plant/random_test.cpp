// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "numerics/random.h"

using namespace fdisim::numerics;

SCENARIO("A random stream is fixed by its seed", "[plant][random]") {
  GIVEN("two streams with the same seed and one with another") {
    RandomStream a(12345), b(12345), c(12346);
    WHEN("each draws a mix of uniforms and normals") {
      bool same = true, differs = false;
      for (int i = 0; i < 1000; ++i) {
        const double xa = (i % 3 == 0) ? a.uniform() : a.normal();
        const double xb = (i % 3 == 0) ? b.uniform() : b.normal();
        const double xc = (i % 3 == 0) ? c.uniform() : c.normal();
        same = same && xa == xb;
        differs = differs || xa != xc;
      }
      THEN("equal seeds give equal sequences, different seeds different ones") {
        CHECK(same);
        CHECK(differs);
      }
    }
  }

  GIVEN("seed 42") {
    // Pinned once from this implementation: std::mt19937_64's output is fixed by the
    // standard, so a change here means our transform (or the seeding) changed.
    THEN("the first uniform and the first two normals are the recorded values") {
      RandomStream u(42);
      CHECK(u.uniform() == 0x1.82a3befaddcbcp-1);
      RandomStream n(42);
      CHECK(n.normal() == 0x1.4b37d0b4daa8fp+0);
      CHECK(n.normal() == 0x1.68f438d8aec29p-1);
    }
  }
}

SCENARIO("Component seeds are derived from the scenario seed and the name", "[plant][random]") {
  THEN("different names, or different scenario seeds, give different seeds") {
    CHECK(derive_seed(1, "plant") != derive_seed(1, "sensors"));
    CHECK(derive_seed(1, "sensors") != derive_seed(2, "sensors"));
    CHECK(derive_seed(1, "") != derive_seed(2, ""));
  }
  THEN("the rule is fixed: a pinned value") {
    CHECK(derive_seed(1, "sensors") == 14648488730383503370ULL);
  }
}

SCENARIO("Uniform and normal variates have the right distribution", "[plant][random]") {
  GIVEN("a stream and 1e6 draws of each kind") {
    constexpr int kN = 1'000'000;
    RandomStream rng(derive_seed(7, "statistics"));
    double sum_u = 0.0, min_u = 1.0, max_u = 0.0;
    for (int i = 0; i < kN; ++i) {
      const double x = rng.uniform();
      sum_u += x;
      min_u = std::min(min_u, x);
      max_u = std::max(max_u, x);
    }
    double sum = 0.0, sum_sq = 0.0;
    int within_one_sigma = 0;
    for (int i = 0; i < kN; ++i) {
      const double x = rng.normal();
      sum += x;
      sum_sq += x * x;
      if (std::abs(x) < 1.0) ++within_one_sigma;
    }
    const double mean = sum / kN;
    const double variance = sum_sq / kN - mean * mean;
    THEN("the uniforms lie in [0, 1) with mean 1/2 (5 standard errors: 5 * 0.29 / 1000)") {
      CHECK(min_u >= 0.0);
      CHECK(max_u < 1.0);
      CHECK(std::abs(sum_u / kN - 0.5) < 5.0 * std::sqrt(1.0 / 12.0 / kN));
    }
    THEN("mean 0 and variance 1 within 5 standard errors (1e-3 and sqrt(2) 1e-3)") {
      CHECK(std::abs(mean) < 5.0 * 1e-3);
      CHECK(std::abs(variance - 1.0) < 5.0 * std::sqrt(2.0 / kN));
    }
    THEN("68.27 % lie within one sigma (5 standard errors of a binomial proportion)") {
      const double p = 0.682689492137;
      CHECK(std::abs(static_cast<double>(within_one_sigma) / kN - p) <
            5.0 * std::sqrt(p * (1.0 - p) / kN));
    }
  }
}
