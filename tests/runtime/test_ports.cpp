// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "fdisim_msgs.h"
#include "runtime/channel.h"
#include "runtime/digest.h"
#include "runtime/ports.h"

using fdisim::runtime::Edge;
using fdisim::runtime::required_step;

SCENARIO("an input is gathered by step number from its producer's schedule") {
  GIVEN("a producer at every step") {
    THEN("a same-step edge reads step k, a previous-step edge step k-1") {
      CHECK(required_step(10, Edge::same_step, 1) == 10);
      CHECK(required_step(10, Edge::previous_step, 1) == 9);
      CHECK(required_step(0, Edge::previous_step, 1) == -1);
    }
  }
  GIVEN("a producer at every 4th step (a slower component)") {
    THEN("the consumer holds the producer's latest sample at or before the edge's step") {
      CHECK(required_step(0, Edge::same_step, 4) == 0);
      CHECK(required_step(3, Edge::same_step, 4) == 0);
      CHECK(required_step(4, Edge::same_step, 4) == 4);
      CHECK(required_step(4, Edge::previous_step, 4) == 0);
      CHECK(required_step(5, Edge::previous_step, 4) == 4);
      CHECK(required_step(9, Edge::previous_step, 4) == 8);
    }
  }
}

SCENARIO("the in-process ring finds samples by step, never by arrival") {
  fdisim::runtime::RingChannel<fdisim::msg::SensorReadings> ring;
  fdisim::msg::SensorReadings s;
  for (int k = 0; k < 6; ++k) {
    s.altitude_m(100.0 + k);
    ring.publish(k, s);
  }
  REQUIRE(ring.find(5) != nullptr);
  CHECK(ring.find(5)->altitude_m() == 105.0);
  CHECK(ring.find(2)->altitude_m() == 102.0);
  CHECK(ring.find(1) == nullptr);  // older than the ring keeps
  CHECK(ring.find(6) == nullptr);  // not published yet
}

SCENARIO("a sample digest covers every field") {
  fdisim::msg::AircraftState a;
  fdisim::msg::AircraftState b;
  CHECK(fdisim::runtime::sample_digest(a) == fdisim::runtime::sample_digest(b));
  b.beta_rad(1e-300);  // the last field, and a tiny value
  CHECK(fdisim::runtime::sample_digest(a) != fdisim::runtime::sample_digest(b));
  b = a;
  b.header().step(1);
  CHECK(fdisim::runtime::sample_digest(a) != fdisim::runtime::sample_digest(b));
  b = a;
  b.position_N_m()[0] = -0.0;  // a different bit pattern is a different run
  CHECK(fdisim::runtime::sample_digest(a) != fdisim::runtime::sample_digest(b));
}
