// SPDX-License-Identifier: MIT
// The hierarchical bank of Rupp Sec. 3.6 (Fig. 29) on the linear truth. The thesis made no
// dual-failure simulations; these are ours. The first failure comes at 4.5 s as in the
// thesis; a failure near a zero crossing of the excitation (e.g. 3.0 s) is first declared as
// the wrong aileron, and level 1 then stays on the wrong branch (docs/notes/mmae-history.md).
#include <catch2/catch.hpp>

#include "thesis_setup.h"

using namespace fdisim::diagnosis;
using namespace fdisim::diagnosis::testing;
using fdisim::numerics::LinearModel;

namespace {

int index_of(const Mmae& bank, const std::string& name) {
  const auto& n = bank.hypothesis_names();
  return static_cast<int>(std::find(n.begin(), n.end(), name) - n.begin());
}

struct Trace {
  int first_level_1_step = -1;
  int last_level = 0;
  int last_declared = -1;
  double last_p_nf = 0.0;
  int level_changes = 0;
};

// Aileron 1 fails hard over [t1, t2); roll-rate sensor 1 fails hard from t3 on.
Trace run(Mmae& bank, double t1, double t2, double t3, double duration) {
  const LinearModel m = rupp_a8_model();
  LinearTruth truth(m, 5);
  fdisim::numerics::RandomStream noise(6);
  // The inputs of Rupp Sec. 4.3: with the 0.0873 rad inputs of Sec. 3.5 the roll rate left
  // after an aileron 1 failure (about 0.03 rad/s) is close to the sensor noise and the second
  // (sensor) failure takes several seconds to tell apart.
  const auto command = sine_inputs(0.2618, 1.0, true);
  Trace tr;
  for (int k = 0; k < static_cast<int>(duration / 0.005); ++k) {
    const double t = k * 0.005;
    Eigen::VectorXd y = truth.measure_deviation();
    if (t >= t3) y(rupp::kRollRate1) = 0.02 * noise.normal();
    const Eigen::VectorXd cmd = command(t);
    Eigen::VectorXd u = truth.actuate(cmd);
    if (t >= t1 && t < t2) u(rupp::kAileron1) = 0.0;
    const Mmae::Output out = bank.step({m.u_op + cmd, m.y_op + y});
    if (out.level != tr.last_level) ++tr.level_changes;
    if (out.level == 1 && tr.first_level_1_step < 0) tr.first_level_1_step = k;
    tr.last_level = out.level;
    tr.last_declared = out.declared;
    tr.last_p_nf = out.probabilities(0);
    truth.advance(u, 0.005);
  }
  return tr;
}

}  // namespace

TEST_CASE("Hierarchical MMAE: level 1 isolates a second failure after the first") {
  Mmae::Params p = thesis_mmae_params();
  p.dual_failures = true;
  Mmae bank(p);
  CHECK(bank.hypothesis_names().size() == 1 + 8 + 28);
  CHECK(bank.filters_on_line() == 9);
  const Trace tr = run(bank, 4.5, 1e9, 8.0, 12.0);
  CHECK(tr.first_level_1_step * 0.005 > 4.5);
  CHECK(tr.first_level_1_step * 0.005 < 5.0);
  CHECK(tr.last_level == 1);
  CHECK(tr.level_changes == 1);
  CHECK(bank.filters_on_line() == 1 + 1 + 7);  // no failure, aileron 1, 7 duals with it
  CHECK(tr.last_declared == index_of(bank, "aileron_1_rad+p_1_radps"));
  CHECK(bank.filter(index_of(bank, "aileron_2_rad")) == nullptr);
}

TEST_CASE("Hierarchical MMAE: backs out to level 0 through the no-failure hypothesis") {
  Mmae::Params p = thesis_mmae_params();
  p.dual_failures = true;
  Mmae bank(p);
  const Trace tr = run(bank, 4.5, 7.5, 1e9, 12.0);  // aileron 1 recovers at 7.5 s
  CHECK(tr.level_changes == 2);
  CHECK(tr.last_level == 0);
  CHECK(tr.last_declared == -1);
  CHECK(tr.last_p_nf > 0.9);
  CHECK(bank.filters_on_line() == 9);
}
