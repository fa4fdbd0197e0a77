// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "dds/coordinator/ledger.h"
#include "runtime/digest.h"
#include "runtime/run_fingerprint.h"

using fdisim::coordinator::Ledger;

namespace {

// The in-process order: step ascending, then member name ascending.
std::uint64_t reference(std::int64_t last) {
  fdisim::runtime::RunFingerprint f;
  for (std::int64_t k = 0; k <= last; ++k) {
    f.fold(k, fdisim::runtime::fnv1a64("a"), 100 + static_cast<std::uint64_t>(k));
    if (k % 2 == 0) f.fold(k, fdisim::runtime::fnv1a64("b"), 200 + static_cast<std::uint64_t>(k));
  }
  return f.value();
}

}  // namespace

TEST_CASE("the ledger folds in step-then-name order whatever order the reports arrive in") {
  const std::int64_t last = 9;
  Ledger ledger({"b", "a"}, last, 4);
  CHECK(ledger.grant() == 3);  // window of 4 from step -1
  // b (divider 2) reports everything at once, before a reports anything.
  std::vector<std::pair<std::int64_t, std::uint64_t>> b;
  for (std::int64_t k = 0; k <= last; k += 2)
    b.emplace_back(k, 200 + static_cast<std::uint64_t>(k));
  ledger.report("b", last, b);
  CHECK(ledger.complete_through() == -1);
  for (std::int64_t k = 0; k <= last; k += 3) {
    std::vector<std::pair<std::int64_t, std::uint64_t>> a;
    for (std::int64_t j = k; j < std::min(k + 3, last + 1); ++j)
      a.emplace_back(j, 100 + static_cast<std::uint64_t>(j));
    ledger.report("a", std::min(k + 2, last), a);
    CHECK(ledger.complete_through() == std::min(k + 2, last));
  }
  CHECK(ledger.all_done());
  CHECK(ledger.fingerprint() == reference(last));
  CHECK_FALSE(ledger.report("c", 0, {}));
}

TEST_CASE("the grant is the slowest member's completed step plus the window") {
  Ledger ledger({"x", "y"}, 100, 10);
  ledger.report("x", 50, {});
  CHECK(ledger.grant() == 9);
  ledger.report("y", 20, {});
  CHECK(ledger.grant() == 30);
  ledger.report("y", 95, {});
  CHECK(ledger.grant() == 60);
  ledger.report("x", 100, {});
  CHECK(ledger.grant() == 100);  // never past the last step
  CHECK_THROWS_AS(Ledger({"x"}, 10, 0), std::invalid_argument);
}
