// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runtime/run_fingerprint.h"

namespace fdisim::coordinator {

/// The coordinator's book of a run (no DDS): what each member has completed, the digests not
/// yet folded, the fingerprint folded in the in-process order (step ascending, member name
/// ascending), and the grant that follows from it.
class Ledger {
 public:
  /// `members` are the component names; `last_step` the run's final base step.
  Ledger(std::vector<std::string> members, std::int64_t last_step, std::int64_t window);

  /// A member reports that every step <= completed is computed, with the digests of the steps
  /// it published since its last report (ascending). Returns false for an unknown member.
  bool report(const std::string& member, std::int64_t completed,
              const std::vector<std::pair<std::int64_t, std::uint64_t>>& digests);

  /// Every step <= this one is complete for every member and folded; -1 before step 0.
  std::int64_t complete_through() const { return folded_through_; }
  /// Members may compute up to this step: min(complete) + window, at most the last step.
  std::int64_t grant() const;
  std::int64_t completed(const std::string& member) const;
  bool all_done() const { return folded_through_ >= last_step_; }
  std::uint64_t fingerprint() const { return fingerprint_.value(); }
  const std::vector<std::string>& members() const { return names_; }

 private:
  struct Book {
    std::int64_t completed = -1;
    std::deque<std::pair<std::int64_t, std::uint64_t>> pending;
    std::uint64_t name_hash = 0;
  };
  void fold();

  std::vector<std::string> names_;  // ascending
  std::map<std::string, Book> books_;
  std::int64_t last_step_;
  std::int64_t window_;
  std::int64_t folded_through_ = -1;
  runtime::RunFingerprint fingerprint_;
};

}  // namespace fdisim::coordinator
