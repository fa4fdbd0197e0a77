// SPDX-License-Identifier: MIT
// A run ends at the first component output that is not sound (issue 24, "a run that says ok is
// ok"): a diagnoser kind registered here turns its verdict bad at a chosen step, and the run
// fails there naming the component, the step, the topic and the field, instead of scoring it.
#include <catch2/catch.hpp>

#include <limits>
#include <memory>
#include <string>

#include "app/harness/harness.h"
#include "config/diagnoser_kinds.h"
#include "config/field_visitors.h"
#include "diagnosis/diagnoser.h"
#include "tests/support/temp_dir.h"

using namespace fdisim;
using Catch::Matchers::Contains;

namespace {

struct BrokenParams {
  int break_at = 0;              ///< the diagnoser step from which the verdict is bad
  std::string what = "nothing";  ///< nothing, isolated, under_test, signal
};

template <class V>
void visit_fields(V& v, BrokenParams& p) {
  v.field({"break_at", "steps", "the diagnoser step from which the verdict is bad",
           fields::at_least(0)},
          p.break_at);
  v.field({"what", "", "nothing, isolated, under_test or signal"}, p.what);
}

// Isolates nothing and reports one signal, until its step `break_at`.
class BrokenVerdict final : public diagnosis::Diagnoser {
 public:
  explicit BrokenVerdict(BrokenParams p) : p_(std::move(p)) {}
  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const diagnosis::Observation&, diagnosis::Verdict& out) override {
    const bool broken = steps_++ >= p_.break_at;
    out.fault_detected = false;
    out.isolated = broken && p_.what == "isolated" ? 2 : -1;
    out.under_test = broken && p_.what == "under_test" ? -3 : -1;
    out.signals[0] = broken && p_.what == "signal" ? std::numeric_limits<double>::infinity() : 0.0;
  }

 private:
  BrokenParams p_;
  int steps_ = 0;
  std::vector<std::string> targets_{"p", "q"};
  std::vector<std::string> signals_{"level"};
};

void register_broken_kind() {
  static const bool registered = [] {
    config::DiagnoserKind kind;
    kind.kind = "test_broken_verdict";
    kind.description = "test: a verdict that turns bad at a chosen step";
    kind.make =
        [](config::MapReader& params,
           const config::DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
      BrokenParams p;
      config::read_fields(params, p);
      params.finish();
      if (!context.trim) return nullptr;
      return std::make_unique<BrokenVerdict>(p);
    };
    kind.params = config::table_params(BrokenParams{});
    config::register_diagnoser_kind(std::move(kind));
    return true;
  }();
  (void)registered;
}

harness::Result run_broken(const std::string& what, int break_at) {
  register_broken_kind();
  const testing::TempDir dir("output-integrity");
  const std::string path =
      dir.write("scenario.yaml", "name: broken-verdict\nbase: " + std::string(FDISIM_SOURCE_DIR) +
                                     "/deploy/scenarios/straight-and-level.yaml\nduration_s: 4\n"
                                     "diagnosers:\n  - {name: broken, kind: test_broken_verdict, "
                                     "rate_hz: 50, params: {what: " +
                                     what + ", break_at: " + std::to_string(break_at) + "}}\n");
  harness::Overrides quick;
  quick.record = false;
  return harness::run_scenario(path, quick);
}

}  // namespace

SCENARIO("a run ends at a diagnoser's first unsound verdict, naming it") {
  // The sound run first, so the failures below are the verdict's, not the set-up's.
  CHECK(run_broken("nothing", 10).run.steps == 800);
  // Diagnoser step 10 at 50 Hz is base step 40 at 200 Hz.
  CHECK_THROWS_WITH(
      run_broken("isolated", 10),
      Contains("broken: step 40: diagnosis/broken: isolated_target = 2") && Contains("2 targets"));
  CHECK_THROWS_WITH(run_broken("under_test", 0),
                    Contains("broken: step 0: diagnosis/broken: under_test = -3"));
  CHECK_THROWS_WITH(run_broken("signal", 25),
                    Contains("broken: step 100: diagnosis/broken: signal level = inf"));
}
