// SPDX-License-Identifier: MIT
#include <cmath>

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "diagnosis/sfdi/decimator.h"
#include "diagnosis/sfdi/decision.h"
#include "diagnosis/sfdi/residual_baseline.h"
#include "diagnosis/sfdi/sfdi_config.h"
#include "diagnosis/sfdi/weight_tuner.h"
#include "diagnosis/sfdi/weights_file.h"
#include "numerics/random.h"

using namespace fdisim::diagnosis::sfdi;

namespace {

OutputVector on_channel(int i, double value) {
  OutputVector x = OutputVector::Zero();
  x[i] = value;
  return x;
}

}  // namespace

SCENARIO("A fault is declared after five consecutive samples above the threshold",
         "[sfdi][decision]") {
  DecisionLogic::Params p;
  p.weights.L = OutputVector::Constant(2.0);  // threshold 1 on L r: r > 0.5 exceeds
  GIVEN("channel q above threshold for four samples, one below, then five") {
    DecisionLogic d(p);
    for (int k = 0; k < 4; ++k) CHECK_FALSE(d.step(on_channel(4, 0.6)).fault_detected);
    CHECK(d.output().run_length[4] == 4);
    CHECK_FALSE(d.step(on_channel(4, 0.4)).fault_detected);
    CHECK(d.output().run_length[4] == 0);
    for (int k = 0; k < 4; ++k) CHECK_FALSE(d.step(on_channel(4, -0.6)).fault_detected);
    THEN("the fifth consecutive sample declares it, isolated to q") {
      const DecisionLogic::Output& o = d.step(on_channel(4, -0.6));
      CHECK(o.fault_detected);
      CHECK(o.isolated == 4);
      CHECK(o.weighted[4] == Approx(-1.2));
    }
    AND_THEN("it is latched: later samples on another channel do not change it") {
      for (int k = 0; k < 5; ++k) d.step(on_channel(4, -0.6));
      for (int k = 0; k < 10; ++k) d.step(on_channel(7, 3.0));
      CHECK(d.output().isolated == 4);
    }
  }
  GIVEN("exactly the threshold") {
    DecisionLogic d(p);
    for (int k = 0; k < 10; ++k) d.step(on_channel(0, 0.5));
    THEN("it does not exceed it") { CHECK_FALSE(d.output().fault_detected); }
  }
  GIVEN("two channels firing on the same sample") {
    DecisionLogic d(p);
    OutputVector x = OutputVector::Zero();
    x[1] = 0.7;
    x[8] = -0.9;
    for (int k = 0; k < 5; ++k) d.step(x);
    THEN("the larger weighted residual is isolated") { CHECK(d.output().isolated == 8); }
  }
  GIVEN("a second channel crossing just after the first, further over the threshold") {
    OutputVector x = OutputVector::Zero();
    x[1] = 0.6;  // over the threshold from sample 1
    for (bool largest : {true, false}) {
      p.isolate_largest_exceeding = largest;
      DecisionLogic d(p);
      for (int k = 0; k < 5; ++k) {
        x[8] = k >= 3 ? -0.9 : 0.0;  // over it from sample 4, run of 2 at the declaration
        d.step(x);
      }
      REQUIRE(d.output().fault_detected);
      THEN("isolated to it, or (rule off) to the channel whose run completed") {
        CHECK(d.output().isolated == (largest ? 8 : 1));
      }
    }
  }
  GIVEN("no latch, released after one quiet sample") {
    p.latch = false;
    p.release_samples = 1;
    DecisionLogic d(p);
    for (int k = 0; k < 5; ++k) d.step(on_channel(2, 0.6));
    CHECK(d.output().fault_detected);
    d.step(on_channel(2, 0.0));
    CHECK_FALSE(d.output().fault_detected);
    CHECK(d.output().isolated == -1);
  }
  p.weights.L[3] = 0.0;
  CHECK_THROWS_AS(DecisionLogic(p), std::invalid_argument);
}

SCENARIO("Without latch an alarm is an episode that ends when the evidence goes (issue 21)",
         "[sfdi][decision]") {
  DecisionLogic::Params p;
  p.weights.L = OutputVector::Constant(2.0);  // r > 0.5 exceeds the threshold 1
  p.latch = false;
  p.release_samples = 5;
  DecisionLogic d(p);
  GIVEN("a fault on q declared, then a drift charging ay further during the alarm") {
    for (int k = 0; k < 5; ++k) d.step(on_channel(4, 0.8));
    REQUIRE(d.output().isolated == 4);
    OutputVector x = on_channel(4, 0.8);
    x[7] = 2.0;  // ay far over the threshold, q still over it
    for (int k = 0; k < 10; ++k) d.step(x);
    THEN("the episode keeps its first isolation") { CHECK(d.output().isolated == 4); }
    WHEN("every channel is back under the threshold for four samples, one over, then five") {
      for (int k = 0; k < 4; ++k) d.step(on_channel(4, 0.3));
      CHECK(d.output().fault_detected);
      CHECK(d.output().quiet_samples == 4);
      d.step(on_channel(1, 0.6));  // one sample over: the quiet run starts again
      CHECK(d.output().quiet_samples == 0);
      for (int k = 0; k < 4; ++k) CHECK(d.step(on_channel(4, 0.3)).fault_detected);
      THEN("the fifth quiet sample ends it") {
        CHECK_FALSE(d.step(on_channel(4, 0.3)).fault_detected);
        CHECK(d.output().isolated == -1);
      }
      AND_THEN("a later fault on az is declared after its own five samples, as az") {
        d.step(on_channel(4, 0.3));
        for (int k = 0; k < 4; ++k) CHECK_FALSE(d.step(on_channel(8, -0.9)).fault_detected);
        CHECK(d.step(on_channel(8, -0.9)).isolated == 8);
      }
    }
  }
  GIVEN("the same samples with latch") {
    p.latch = true;
    DecisionLogic l(p);
    for (int k = 0; k < 5; ++k) l.step(on_channel(4, 0.8));
    for (int k = 0; k < 20; ++k) l.step(OutputVector::Zero());
    for (int k = 0; k < 5; ++k) l.step(on_channel(8, -0.9));
    THEN("the first isolation stays for ever (the paper's rule, preset project)") {
      CHECK(l.output().fault_detected);
      CHECK(l.output().isolated == 4);
    }
  }
  p.release_samples = 0;
  CHECK_THROWS_AS(DecisionLogic(p), std::invalid_argument);
}

SCENARIO("The LP weights of Eq. (10) on synthetic residuals", "[sfdi][lp]") {
  GIVEN("residuals with a known peak on each channel") {
    WeightTuner t;
    fdisim::numerics::RandomStream rng(3);
    OutputVector peak;
    peak << 2.0, 0.05, 0.04, 0.01, 0.02, 0.03, 0.5, 0.25, 0.125;
    for (int k = 0; k < 1000; ++k) {
      OutputVector r;
      for (int i = 0; i < kOutputs; ++i) r[i] = peak[i] * (2.0 * rng.uniform() - 1.0) * 0.9;
      t.add(r);
    }
    t.add(-peak);  // the worst sample, negative
    const SfdiWeights w = t.solve(1.0);
    THEN("L_i is the supremum 1 / max |r_i| and every sample is feasible") {
      for (int i = 0; i < kOutputs; ++i) CHECK(w.L[i] == Approx(1.0 / peak[i]));
      CHECK(t.samples() == 1001);
    }
    THEN("a margin scales the weights into the open feasible set") {
      const SfdiWeights m = t.solve(0.8);
      for (int i = 0; i < kOutputs; ++i) {
        CHECK(m.L[i] * peak[i] == Approx(0.8));
        CHECK(m.L[i] * peak[i] < 1.0);
      }
    }
    THEN("merging another run takes the larger peaks") {
      WeightTuner other;
      other.add(2.0 * peak);
      t.merge(other);
      CHECK(t.solve(1.0).L[0] == Approx(0.25));
    }
  }
  GIVEN("a channel that never moved") {
    WeightTuner t;
    t.add(on_channel(0, 1.0));
    THEN("Eq. (10) is unbounded and the tuner says so") {
      CHECK_THROWS_AS(t.solve(0.9), std::logic_error);
    }
  }
  CHECK_THROWS_AS(WeightTuner().solve(0.9), std::logic_error);
}

SCENARIO("The weights file round-trips and rejects bad input", "[sfdi][lp]") {
  SfdiWeights w;
  for (int i = 0; i < kOutputs; ++i) w.L[i] = 1.0 / (3.0 + i);
  std::stringstream s;
  write_weights(s, w, "tuned on\ntwo runs");
  const SfdiWeights r = read_weights(s);
  for (int i = 0; i < kOutputs; ++i) CHECK(r.L[i] == w.L[i]);
  std::istringstream wrong_name("sfdi-weights 1\nV 1\nbeta 2\n");
  CHECK_THROWS_WITH(read_weights(wrong_name),
                    Catch::Contains("line 3") && Catch::Contains("alpha"));
  std::istringstream short_file("sfdi-weights 1\nV 1\n");
  CHECK_THROWS_AS(read_weights(short_file), std::runtime_error);
  std::istringstream no_header("V 1\n");
  CHECK_THROWS_AS(read_weights(no_header), std::runtime_error);
}

SCENARIO("The decimator averages each observer period", "[sfdi][decision]") {
  Decimator d(4);
  SfdiObserver::Input in;
  in.deflection_rad = fdisim::model::SurfaceVector::Zero(2);
  for (int k = 1; k <= 3; ++k) {
    in.y_m = OutputVector::Constant(k);
    in.throttle = k;
    CHECK_FALSE(d.add(in));
  }
  in.y_m = OutputVector::Constant(10.0);
  in.throttle = 10.0;
  REQUIRE(d.add(in));
  CHECK(d.output().y_m[5] == Approx(4.0));
  CHECK(d.output().throttle == Approx(4.0));
  in.y_m = OutputVector::Constant(1.0);
  CHECK_FALSE(d.add(in));  // a new period starts
}

SCENARIO("The decimator averages the heading across the +-pi wrap", "[sfdi][decision]") {
  Decimator d(2);
  SfdiObserver::Input in;
  in.deflection_rad = fdisim::model::SurfaceVector::Zero(2);
  in.heading_rad = M_PI - 0.01;
  CHECK_FALSE(d.add(in));
  in.heading_rad = -M_PI + 0.03;  // 0.04 rad further on, past the wrap
  REQUIRE(d.add(in));
  CHECK(std::remainder(d.output().heading_rad - (M_PI + 0.01), 2.0 * M_PI) ==
        Approx(0.0).margin(1e-12));
  CHECK(std::abs(d.output().heading_rad) <= M_PI);
}

SCENARIO("The sfdi presets: robust first (the default), project and paper latched",
         "[sfdi][unit]") {
  const auto& presets = sfdi_presets();
  REQUIRE(presets.size() == 3);
  CHECK(std::string(presets[0].name) == "robust");
  CHECK(std::string(presets[1].name) == "project");
  CHECK(std::string(presets[2].name) == "paper");
  CHECK_FALSE(presets[0].value.latch);
  CHECK(presets[1].value.latch);
  CHECK(presets[2].value.latch);
  CHECK_FALSE(presets[2].value.attitude_aiding);
  THEN("release_s becomes observer steps of 0.1 s") {
    SfdiConfig c = presets[0].value;
    c.release_s = 0.8;
    const auto o =
        observer_params(c, fdisim::model::AircraftParams{}, fdisim::model::TrimRequest{}, 20);
    CHECK(o.release_samples == 8);
    CHECK_FALSE(o.latch);
    CHECK(o.baseline_tau_steps == Approx(300.0));
    CHECK(presets[1].value.baseline_tau_s == 0.0);
  }
}

SCENARIO("The residual baseline removes a fault-free offset and never learns a fault",
         "[sfdi][decision]") {
  ResidualBaseline::Params p;
  p.tau_steps = 100.0;
  p.start_steps = 10;
  p.max_weighted = 0.8;
  p.L = OutputVector::Constant(2.0);  // |b_i| <= 0.4
  GIVEN("a constant offset of 0.3 on ax from the first step") {
    ResidualBaseline b(p);
    const OutputVector offset = on_channel(6, 0.3);
    for (int k = 0; k < 10; ++k) CHECK(b.step(offset, false)[6] == Approx(0.3));
    THEN("after the start-up steps the running mean takes it at once") {
      CHECK(b.step(offset, false)[6] == Approx(0.0).margin(1e-12));
      CHECK(b.baseline()[6] == Approx(0.3));
    }
  }
  GIVEN("an offset beyond the clamp") {
    ResidualBaseline b(p);
    for (int k = 0; k < 50; ++k) b.step(on_channel(8, -1.0), false);
    THEN("only max_weighted / L_i of it is removed") {
      CHECK(b.baseline()[8] == Approx(-0.4));
      CHECK(b.step(on_channel(8, -1.0), false)[8] == Approx(-0.6));
    }
  }
  GIVEN("a learnt baseline, then a fault while frozen (an alarm)") {
    ResidualBaseline b(p);
    for (int k = 0; k < 50; ++k) b.step(on_channel(3, 0.1), false);
    for (int k = 0; k < 500; ++k) b.step(on_channel(3, 5.0), true);
    THEN("the fault is not learnt") { CHECK(b.baseline()[3] == Approx(0.1)); }
  }
  GIVEN("after the running mean, an exponential mean of time constant tau") {
    ResidualBaseline b(p);
    for (int k = 0; k < 200; ++k) b.step(OutputVector::Zero(), false);
    for (int k = 0; k < 100; ++k) b.step(on_channel(0, 0.2), false);
    THEN("a step of 0.2 is learnt as 0.2 (1 - (1 - 1/tau)^tau) after tau samples") {
      CHECK(b.baseline()[0] == Approx(0.2 * (1.0 - std::pow(1.0 - 0.01, 100))));
    }
  }
  p.max_weighted = 1.0;
  CHECK_THROWS_AS(ResidualBaseline(p), std::invalid_argument);
}
