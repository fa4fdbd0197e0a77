// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

// Which diagnosers take part in a run at which base step, and which one is active
// (docs/ARCHITECTURE.md, "Membership changes"). Built from the scenario (its
// `diagnosers:`, `active_diagnoser:` and `diagnoser_changes:`) in every process of a run;
// a launched run appends the live changes (`fdisim ctl`) that the coordinator grants, always
// at a step beyond every step granted so far, so every process sees each change before it may
// compute the step it takes effect at. Components other than diagnosers are always present.
namespace fdisim::runtime {

/// One change of the membership, in effect from base step `step` on.
struct MembershipChange {
  enum class Action { add, remove, activate };
  std::int64_t step = 0;  ///< base step, a multiple of the named diagnoser's rate divider
  Action action = Action::add;
  std::string name;  ///< a diagnoser defined in the scenario
};

const char* action_name(MembershipChange::Action action);
/// "add", "remove" or "activate"; false for anything else.
bool parse_action(const std::string& text, MembershipChange::Action* action);

class Membership {
 public:
  /// No diagnosers: every component is always present and none is active.
  Membership() = default;
  /// `diagnosers`: (name, rate divider) of every diagnoser the scenario defines; those in
  /// `initial` are present from step 0; `active` (one of `initial`, or empty when there is
  /// none) is active from step 0. Throws std::invalid_argument.
  Membership(std::vector<std::pair<std::string, int>> diagnosers,
             const std::vector<std::string>& initial, const std::string& active);

  /// Adds a change: it goes after every change of a step <= its own (equal steps apply in
  /// the order they were added), and the whole schedule is checked again, so a live change
  /// that contradicts a scheduled later one is refused too. Throws std::invalid_argument with
  /// what is wrong (the membership is then unchanged): an unknown diagnoser, a step off the
  /// diagnoser's rate, adding a present one, removing an absent or the active one, activating
  /// an absent one.
  void apply(const MembershipChange& change);

  /// Whether `name` computes (and publishes) at base step k. Non-diagnosers: always.
  bool present(const std::string& name, std::int64_t k) const;
  /// Whether `name` is present at k but was not at the previous step it was due (it joins
  /// at k, from its initial state).
  bool joins_at(const std::string& name, std::int64_t k) const;
  /// The diagnoser active at base step k; empty when there is none.
  const std::string& active_at(std::int64_t k) const;
  /// Whether `name` is a diagnoser of the scenario.
  bool defines(const std::string& name) const;
  /// Its rate divider (1 for a name it does not define).
  int divider(const std::string& name) const;
  /// The smallest step >= k that is a multiple of `name`'s divider.
  std::int64_t boundary_at_or_after(const std::string& name, std::int64_t k) const;

  /// Every change, in the order they apply (ascending step).
  const std::vector<MembershipChange>& changes() const { return changes_; }
  /// The present intervals [from, to) of `name` (to = INT64_MAX while it stays).
  std::vector<std::pair<std::int64_t, std::int64_t>> intervals(const std::string& name) const;
  /// The defined diagnoser names, scenario order.
  std::vector<std::string> names() const;

 private:
  struct Entry {
    std::string name;
    int divider = 1;
    std::vector<std::pair<std::int64_t, std::int64_t>> present;  // [from, to)
  };
  const Entry* find(const std::string& name) const;
  Entry* find(const std::string& name);
  std::string defined_list() const;
  void rebuild();  // intervals and active_ from initial_, initial_active_ and changes_

  std::vector<Entry> entries_;
  std::vector<std::string> initial_;
  std::string initial_active_;
  std::vector<std::pair<std::int64_t, std::string>> active_;  // (from step, name), ascending
  std::vector<MembershipChange> changes_;
};

}  // namespace fdisim::runtime
