// SPDX-License-Identifier: MIT
// The coordinator's heartbeat to the launch (dds/coordinator/heartbeat.h): beats through a pipe,
// read back line by line however the reads split them.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>
#include <chrono>
#include <thread>

#include "dds/coordinator/heartbeat.h"

using fdisim::coordinator::HeartbeatReader;
using fdisim::coordinator::HeartbeatWriter;
using Clock = std::chrono::steady_clock;

SCENARIO("the launch reads the coordinator's beats however the pipe splits them") {
  HeartbeatReader r;
  const auto t0 = Clock::now();
  CHECK_FALSE(r.last_beat());
  CHECK(r.complete_step() == -1);
  CHECK_FALSE(r.take("12", 2, t0));  // half a line is no beat yet
  CHECK_FALSE(r.last_beat());
  CHECK(r.take("0\n-1\n1", 6, t0));
  CHECK(r.complete_step() == -1);
  CHECK(r.take("25\nnot a beat\n", 14, t0 + std::chrono::seconds(1)));
  CHECK(r.complete_step() == 125);
  CHECK(*r.last_beat() == t0 + std::chrono::seconds(1));
  CHECK_FALSE(r.finishing());
  CHECK(r.take("finishing 130\n", 14, t0));
  CHECK(r.finishing());
  CHECK(r.complete_step() == 130);
}

SCENARIO("the coordinator beats at most once a period, and at once when it finishes") {
  int fds[2];
  REQUIRE(::pipe2(fds, O_NONBLOCK) == 0);
  HeartbeatWriter w(fds[1], std::chrono::milliseconds(200));
  w.beat(1);
  w.beat(2);  // within the period: dropped
  w.beat(3, true);
  char buffer[128];
  const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
  REQUIRE(n > 0);
  CHECK(std::string(buffer, static_cast<std::size_t>(n)) == "1\nfinishing 3\n");
  std::this_thread::sleep_for(std::chrono::milliseconds(220));
  w.beat(4);
  CHECK(::read(fds[0], buffer, sizeof buffer) == 2);
  ::close(fds[0]);
  ::close(fds[1]);
  HeartbeatWriter none;  // no launch watching: nothing to write, nothing fails
  none.beat(5);
}
