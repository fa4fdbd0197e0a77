// SPDX-License-Identifier: MIT
#include "dds/coordinator/ledger.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "runtime/digest.h"

namespace fdisim::coordinator {

Ledger::Ledger(std::vector<std::string> members, std::int64_t last_step, std::int64_t window)
    : names_(std::move(members)), last_step_(last_step), window_(window) {
  if (window_ < 1) throw std::invalid_argument("window: expected at least 1 step");
  std::sort(names_.begin(), names_.end());
  for (const auto& n : names_) books_[n].name_hash = runtime::fnv1a64(n);
}

bool Ledger::report(const std::string& member, std::int64_t completed,
                    const std::vector<std::pair<std::int64_t, std::uint64_t>>& digests) {
  auto it = books_.find(member);
  if (it == books_.end()) return false;
  Book& b = it->second;
  for (const auto& d : digests) {
    if (d.first > b.completed && (b.pending.empty() || d.first > b.pending.back().first)) {
      b.pending.push_back(d);
    }
  }
  b.completed = std::max(b.completed, std::min(completed, last_step_));
  fold();
  return true;
}

// In-process order (RunFingerprint): step ascending, then member name ascending; a step is
// folded only once every member has completed it, so arrival order never matters.
void Ledger::fold() {
  std::int64_t through = std::numeric_limits<std::int64_t>::max();
  for (const auto& [name, b] : books_) through = std::min(through, b.completed);
  for (std::int64_t k = folded_through_ + 1; k <= through; ++k) {
    for (const auto& name : names_) {
      Book& b = books_[name];
      if (!b.pending.empty() && b.pending.front().first == k) {
        fingerprint_.fold(k, b.name_hash, b.pending.front().second);
        b.pending.pop_front();
      }
    }
  }
  if (through > folded_through_) folded_through_ = through;
}

std::int64_t Ledger::grant() const { return std::min(last_step_, folded_through_ + window_); }

std::int64_t Ledger::completed(const std::string& member) const {
  auto it = books_.find(member);
  return it == books_.end() ? -1 : it->second.completed;
}

}  // namespace fdisim::coordinator
