// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "fdisim_msgs.h"
#include "runtime/in_process_runner.h"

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
      : Component(declaration(std::move(name), divider, inputs, output)),
        specs_(std::move(inputs)),
        out_topic_(std::move(output)),
        log_(log) {}

  static runtime::ComponentDecl declaration(std::string name, int divider,
                                            const std::vector<In>& inputs,
                                            const std::string& output) {
    runtime::ComponentDecl d{std::move(name), divider};
    for (const In& in : inputs) d.input<msg::SensorReadings>(in.topic, in.edge);
    if (!output.empty()) d.output<msg::SensorReadings>(output);
    return d;
  }

  void connect(runtime::Ports& ports) override {
    for (const In& in : specs_) inputs_.push_back(ports.input<msg::SensorReadings>(in.topic));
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
      CHECK_THROWS_WITH(runner.add(toy("a", 1, {}, "y")),
                        Catch::Contains("two components are named 'a'"));
    }
  }
}

SCENARIO("the fingerprint sees any change of any published value") {
  auto run = [](double offset) {
    runtime::InProcessRunner runner(1);
    struct Source final : runtime::Component {
      explicit Source(double o)
          : Component(runtime::ComponentDecl{"source", 1}.output<msg::SensorReadings>("s")),
            offset(o) {}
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

SCENARIO("the wiring check needs the declarations only, no component") {
  using runtime::ComponentDecl;
  auto decl = [](std::string name, const char* in, Edge edge, const char* out) {
    ComponentDecl d(std::move(name));
    if (in) d.input<msg::SensorReadings>(in, edge);
    if (out) d.output<msg::SensorReadings>(out);
    return d;
  };
  WHEN("a loop is made of same-step edges only") {
    THEN("it names the loop") {
      CHECK_THROWS_WITH(runtime::check_dataflow({decl("a", "c_out", Edge::same_step, "a_out"),
                                                 decl("b", "a_out", Edge::same_step, "b_out"),
                                                 decl("c", "b_out", Edge::same_step, "c_out")}),
                        Catch::Contains("a -> b -> c -> a"));
    }
  }
  WHEN("one edge of the loop is previous_step") {
    const runtime::Dataflow flow =
        runtime::check_dataflow({decl("plant", "cmd", Edge::previous_step, "state"),
                                 decl("sensors", "state", Edge::same_step, "meas"),
                                 decl("controller", "meas", Edge::same_step, "cmd")});
    THEN("producers run first and every topic knows its producer and consumers") {
      CHECK(flow.schedule == std::vector<std::string>{"plant", "sensors", "controller"});
      REQUIRE(flow.topic("cmd") != nullptr);
      CHECK(flow.topic("cmd")->producer == "controller");
      CHECK(flow.topic("cmd")->consumers == std::vector<std::string>{"plant"});
    }
  }
  WHEN("two declarations use one topic with two types") {
    ComponentDecl a("a");
    a.output<msg::SensorReadings>("x");
    ComponentDecl b("b");
    b.input<msg::AircraftState>("x", Edge::same_step);
    THEN("both types are named") {
      CHECK_THROWS_WITH(runtime::check_dataflow({a, b}), Catch::Contains("topic 'x' is used as") &&
                                                             Catch::Contains("AircraftState"));
    }
  }
  WHEN("a declaration names a port twice") {
    ComponentDecl a("a");
    a.output<msg::SensorReadings>("x");
    THEN("it is refused at once") {
      CHECK_THROWS_WITH(a.output<msg::SensorReadings>("x"),
                        Catch::Contains("declares output 'x' twice"));
    }
  }
}

namespace {

/// Declares an output "x"; its connect() takes what `take` says.
class Taker final : public runtime::Component {
 public:
  enum class Take { declared, undeclared, nothing, wrong_type };
  explicit Taker(Take take)
      : Component(runtime::ComponentDecl("taker").output<msg::SensorReadings>("x")), take_(take) {}
  void connect(runtime::Ports& ports) override {
    if (take_ == Take::declared || take_ == Take::undeclared)
      out_ = ports.output<msg::SensorReadings>("x");
    if (take_ == Take::undeclared) ports.output<msg::SensorReadings>("y");
    if (take_ == Take::wrong_type) ports.output<msg::AircraftState>("x");
    optional_ = ports.output_if_declared<msg::SensorReadings>("z");
  }
  void step(std::int64_t k) override { out_.publish(k, sample_); }

 private:
  Take take_;
  runtime::Output<msg::SensorReadings> out_;
  runtime::Output<msg::SensorReadings> optional_;
  msg::SensorReadings sample_;
};

void prepare_with(Taker::Take take) {
  runtime::InProcessRunner runner(1);
  runner.add(std::make_unique<Taker>(take));
  runner.prepare();
}

}  // namespace

SCENARIO("a component's connect() can take only the ports it declares") {
  CHECK_NOTHROW(prepare_with(Taker::Take::declared));
  CHECK_THROWS_WITH(prepare_with(Taker::Take::undeclared),
                    Catch::Contains("'taker' takes output 'y' that its declaration does not have"));
  CHECK_THROWS_WITH(
      prepare_with(Taker::Take::nothing),
      Catch::Contains("'taker' declares output 'x' but its connect() does not take it"));
  CHECK_THROWS_WITH(prepare_with(Taker::Take::wrong_type), Catch::Contains("but declares"));
}
