// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "runtime/in_process_runner.h"
#include "fdisim_msgs.h"

using namespace fdisim;
using runtime::Edge;
using runtime::Need;

namespace {

/// A toy block on SensorReadings: out = (sum of its inputs' altitude) + 1, logging what it saw.
class Toy final : public runtime::Component {
 public:
  struct In {
    std::string topic;
    Edge edge;
  };
  Toy(std::string name, int divider, std::vector<In> inputs, std::string output,
      std::vector<std::string>* log)
      : Component(std::move(name), divider), specs_(std::move(inputs)), out_topic_(std::move(output)),
        log_(log) {}

  void connect(runtime::Ports& ports) override {
    for (const In& in : specs_) inputs_.push_back(ports.input<msg::SensorReadings>(in.topic, in.edge));
    if (!out_topic_.empty()) out_ = ports.output<msg::SensorReadings>(out_topic_);
  }
  void step(std::int64_t k) override {
    double sum = 0.0;
    std::string seen = name() + "@" + std::to_string(k) + ":";
    for (const auto& in : inputs_) {
      const msg::SensorReadings* s = in.at(k);
      seen += s ? std::to_string(s->header().step()) : std::string("-");
      seen += ",";
      if (s) sum += s->altitude_m();
    }
    if (log_) log_->push_back(seen);
    if (!out_topic_.empty()) {
      sample_.altitude_m(sum + 1.0);
      out_.publish(k, sample_);
    }
  }

 private:
  std::vector<In> specs_;
  std::string out_topic_;
  std::vector<std::string>* log_;
  std::vector<runtime::Input<msg::SensorReadings>> inputs_;
  runtime::Output<msg::SensorReadings> out_;
  msg::SensorReadings sample_;
};

std::unique_ptr<Toy> toy(std::string name, int divider, std::vector<Toy::In> in, std::string out,
                         std::vector<std::string>* log = nullptr) {
  return std::make_unique<Toy>(std::move(name), divider, std::move(in), std::move(out), log);
}

std::uint64_t run_loop(bool reversed, std::vector<std::string>* log = nullptr) {
  runtime::InProcessRunner runner(7);
  std::vector<std::unique_ptr<Toy>> parts;
  parts.push_back(toy("plant", 1, {{"cmd", Edge::previous_step}}, "state", log));
  parts.push_back(toy("sensors", 1, {{"state", Edge::same_step}}, "meas", log));
  parts.push_back(toy("controller", 2, {{"meas", Edge::same_step}}, "cmd", log));
  if (reversed) std::reverse(parts.begin(), parts.end());
  for (auto& p : parts) runner.add(std::move(p));
  runner.prepare();
  for (std::int64_t k = 0; k <= 6; ++k) runner.step(k);
  return runner.fingerprint();
}

}  // namespace

SCENARIO("a feedback loop cut by one delayed edge runs producers first") {
  std::vector<std::string> log;
  run_loop(false, &log);
  THEN("the plant sees the controller's latest command strictly before its step") {
    // controller runs at even steps; plant at k reads the latest controller step <= k-1.
    CHECK(log[0] == "plant@0:-,");
    CHECK(log[1] == "sensors@0:0,");
    CHECK(log[2] == "controller@0:0,");
    CHECK(log[3] == "plant@1:0,");
    CHECK(log[5] == "plant@2:0,");
    CHECK(log[8] == "plant@3:2,");
  }
  THEN("the order components were added changes neither schedule nor fingerprint") {
    CHECK(run_loop(false) == run_loop(true));
  }
}

SCENARIO("the runner refuses dataflows that cannot run") {
  runtime::InProcessRunner runner(1);
  WHEN("a loop is made of same-step edges only") {
    runner.add(toy("a", 1, {{"c_out", Edge::same_step}}, "a_out"));
    runner.add(toy("b", 1, {{"a_out", Edge::same_step}}, "b_out"));
    runner.add(toy("c", 1, {{"b_out", Edge::same_step}}, "c_out"));
    THEN("it names the loop") {
      CHECK_THROWS_WITH(runner.prepare(),
                        Catch::Contains("algebraic loop") && Catch::Contains("a -> b -> c -> a"));
    }
  }
  WHEN("an input has no producer") {
    runner.add(toy("a", 1, {{"nowhere", Edge::same_step}}, "a_out"));
    THEN("it names the component and the topic") {
      CHECK_THROWS_WITH(runner.prepare(), Catch::Contains("'a' reads topic 'nowhere'"));
    }
  }
  WHEN("two components publish one topic") {
    runner.add(toy("a", 1, {}, "x"));
    runner.add(toy("b", 1, {}, "x"));
    THEN("both are named") {
      CHECK_THROWS_WITH(runner.prepare(), Catch::Contains("'x' is published by both 'a' and 'b'"));
    }
  }
  WHEN("two components share a name") {
    runner.add(toy("a", 1, {}, "x"));
    THEN("adding the second is refused") {
      CHECK_THROWS_WITH(runner.add(toy("a", 1, {}, "y")), Catch::Contains("two components are named 'a'"));
    }
  }
}

SCENARIO("the fingerprint sees any change of any published value") {
  auto run = [](double offset) {
    runtime::InProcessRunner runner(1);
    struct Source final : runtime::Component {
      explicit Source(double o) : Component("source", 1), offset(o) {}
      void connect(runtime::Ports& p) override { out = p.output<msg::SensorReadings>("s"); }
      void step(std::int64_t k) override {
        s.altitude_m(static_cast<double>(k) + (k == 3 ? offset : 0.0));
        out.publish(k, s);
      }
      double offset;
      runtime::Output<msg::SensorReadings> out;
      msg::SensorReadings s;
    };
    runner.add(std::make_unique<Source>(offset));
    runner.prepare();
    for (int k = 0; k < 5; ++k) runner.step(k);
    return runner.fingerprint();
  };
  CHECK(run(0.0) == run(0.0));
  CHECK(run(0.0) != run(1e-12));
}
