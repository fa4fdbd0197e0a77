// SPDX-License-Identifier: MIT
// runtime::Membership: who is present when, which diagnoser is active, and the refusals.
#include <catch2/catch.hpp>

#include "runtime/membership.h"

using fdisim::runtime::Membership;
using fdisim::runtime::MembershipChange;
using Action = MembershipChange::Action;

namespace {

Membership two() { return Membership({{"smac", 4}, {"emmae", 4}}, {"smac"}, "smac"); }

MembershipChange change(std::int64_t step, Action a, const std::string& name) {
  return MembershipChange{step, a, name};
}

}  // namespace

TEST_CASE(
    "membership: a late joiner is absent until its step, the active one switches at its step") {
  Membership m = two();
  CHECK(m.present("plant", 0));  // not a diagnoser: always
  CHECK(m.present("smac", 0));
  CHECK_FALSE(m.present("emmae", 0));
  CHECK(m.active_at(0) == "smac");
  m.apply(change(8, Action::add, "emmae"));
  m.apply(change(12, Action::activate, "emmae"));
  m.apply(change(20, Action::activate, "smac"));
  m.apply(change(24, Action::remove, "emmae"));
  CHECK_FALSE(m.present("emmae", 7));
  CHECK(m.present("emmae", 8));
  CHECK(m.joins_at("emmae", 8));
  CHECK_FALSE(m.joins_at("emmae", 12));
  CHECK(m.present("emmae", 23));
  CHECK_FALSE(m.present("emmae", 24));
  CHECK(m.active_at(11) == "smac");
  CHECK(m.active_at(12) == "emmae");
  CHECK(m.active_at(19) == "emmae");
  CHECK(m.active_at(20) == "smac");
  REQUIRE(m.intervals("emmae").size() == 1);
  CHECK(m.intervals("emmae")[0] == std::make_pair<std::int64_t, std::int64_t>(8, 24));
  CHECK(m.boundary_at_or_after("emmae", 13) == 16);
  CHECK(m.boundary_at_or_after("emmae", 16) == 16);
}

TEST_CASE("membership: a removed diagnoser added again joins again") {
  Membership m = two();
  m.apply(change(4, Action::add, "emmae"));
  m.apply(change(8, Action::remove, "emmae"));
  m.apply(change(16, Action::add, "emmae"));
  CHECK(m.present("emmae", 4));
  CHECK_FALSE(m.present("emmae", 12));
  CHECK(m.present("emmae", 16));
  CHECK(m.joins_at("emmae", 16));
  CHECK(m.intervals("emmae").size() == 2);
}

TEST_CASE("membership: bad changes are refused with what is wrong, and leave it unchanged") {
  Membership m = two();
  auto refused = [&](MembershipChange c, const std::string& words) {
    const auto before = m.changes().size();
    try {
      m.apply(c);
      FAIL("accepted " << c.name);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains(words));
    }
    CHECK(m.changes().size() == before);
  };
  refused(change(4, Action::add, "sfdi"), "unknown diagnoser");
  refused(change(4, Action::activate, "emmae"), "not present");
  refused(change(4, Action::add, "smac"), "already present");
  refused(change(4, Action::remove, "smac"), "active diagnoser");
  refused(change(5, Action::add, "emmae"), "rate divider is 4");
  m.apply(change(4, Action::add, "emmae"));
  m.apply(change(8, Action::remove, "emmae"));
  refused(change(12, Action::activate, "emmae"), "removed");
  // A live change may not contradict a scheduled later one.
  m.apply(change(40, Action::add, "emmae"));
  m.apply(change(44, Action::activate, "emmae"));
  refused(change(20, Action::add, "emmae"), "already present");
  CHECK(m.active_at(44) == "emmae");
}

TEST_CASE("membership: the active diagnoser must be present at step 0") {
  CHECK_THROWS_WITH(Membership({{"smac", 4}, {"emmae", 4}}, {"smac"}, "emmae"),
                    Catch::Contains("not present at step 0"));
  CHECK_THROWS_WITH(Membership({{"smac", 4}}, {"sfdi"}, ""), Catch::Contains("unknown diagnoser"));
}
