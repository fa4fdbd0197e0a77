// SPDX-License-Identifier: MIT
#include "runtime/membership.h"

#include <limits>
#include <stdexcept>

namespace fdisim::runtime {
namespace {

constexpr std::int64_t kForever = std::numeric_limits<std::int64_t>::max();
const std::string kNone;

bool inside(const std::vector<std::pair<std::int64_t, std::int64_t>>& intervals, std::int64_t k) {
  for (const auto& [from, to] : intervals) {
    if (k >= from && k < to) return true;
  }
  return false;
}

}  // namespace

const char* action_name(MembershipChange::Action action) {
  switch (action) {
    case MembershipChange::Action::add:
      return "add";
    case MembershipChange::Action::remove:
      return "remove";
    case MembershipChange::Action::activate:
      return "activate";
  }
  return "?";
}

bool parse_action(const std::string& text, MembershipChange::Action* action) {
  for (auto a : {MembershipChange::Action::add, MembershipChange::Action::remove,
                 MembershipChange::Action::activate}) {
    if (text == action_name(a)) {
      *action = a;
      return true;
    }
  }
  return false;
}

Membership::Membership(std::vector<std::pair<std::string, int>> diagnosers,
                       const std::vector<std::string>& initial, const std::string& active)
    : initial_(initial), initial_active_(active) {
  for (auto& [name, divider] : diagnosers) {
    if (divider < 1) throw std::invalid_argument("diagnoser '" + name + "': rate divider < 1");
    entries_.push_back(Entry{name, divider, {}});
  }
  for (const std::string& name : initial) {
    if (!find(name)) {
      throw std::invalid_argument("unknown diagnoser '" + name + "' (defined: " + defined_list() +
                                  ")");
    }
  }
  rebuild();
}

const Membership::Entry* Membership::find(const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

Membership::Entry* Membership::find(const std::string& name) {
  for (Entry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string Membership::defined_list() const {
  std::string list;
  for (const Entry& e : entries_) list += (list.empty() ? "" : ", ") + e.name;
  return list.empty() ? "none" : list;
}

void Membership::apply(const MembershipChange& c) {
  const Entry* e = find(c.name);
  const std::string what =
      std::string(action_name(c.action)) + " '" + c.name + "' at step " + std::to_string(c.step);
  if (!e) {
    throw std::invalid_argument(
        what + ": unknown diagnoser (defined in the scenario's diagnosers: " + defined_list() +
        ")");
  }
  if (c.step < 0) throw std::invalid_argument(what + ": negative step");
  if (c.step % e->divider != 0) {
    throw std::invalid_argument(what + ": not a step of the diagnoser (its rate divider is " +
                                std::to_string(e->divider) + ")");
  }
  const std::vector<MembershipChange> before = changes_;
  auto at = changes_.begin();
  while (at != changes_.end() && at->step <= c.step) ++at;
  changes_.insert(at, c);
  try {
    rebuild();
  } catch (const std::invalid_argument&) {
    changes_ = before;
    rebuild();
    throw;
  }
}

void Membership::rebuild() {
  for (Entry& e : entries_) e.present.clear();
  for (const std::string& name : initial_) {
    Entry* e = find(name);
    if (e->present.empty()) e->present.emplace_back(0, kForever);
  }
  active_.clear();
  if (!initial_active_.empty()) {
    if (!present(initial_active_, 0)) {
      throw std::invalid_argument(
          "active diagnoser '" + initial_active_ +
          "' is not present at step 0 (it must be defined and not added later)");
    }
    active_.emplace_back(0, initial_active_);
  }
  for (const MembershipChange& c : changes_) {
    Entry* e = find(c.name);
    const std::string what =
        std::string(action_name(c.action)) + " '" + c.name + "' at step " + std::to_string(c.step);
    const bool here = present(c.name, c.step);
    switch (c.action) {
      case MembershipChange::Action::add:
        if (here) throw std::invalid_argument(what + ": it is already present");
        e->present.emplace_back(c.step, kForever);
        break;
      case MembershipChange::Action::remove:
        if (!here) throw std::invalid_argument(what + ": it is not present");
        if (active_at(c.step) == c.name) {
          throw std::invalid_argument(what +
                                      ": it is the active diagnoser; activate another one first");
        }
        e->present.back().second = c.step;
        // A later activation of it (scheduled) would now find it absent: checked below.
        break;
      case MembershipChange::Action::activate:
        if (!here) {
          throw std::invalid_argument(
              what + ": it is not present (" +
              (e->present.empty() ? std::string("not added yet") : std::string("removed")) +
              "); add it first");
        }
        if (!active_.empty() && active_.back().first == c.step) {
          active_.back().second = c.name;
        } else {
          active_.emplace_back(c.step, c.name);
        }
        break;
    }
  }
  // An activation after the active one's removal is caught above; a removal that precedes a
  // later activation of the same diagnoser is caught there too (it is absent then).
}

bool Membership::present(const std::string& name, std::int64_t k) const {
  const Entry* e = find(name);
  return !e || inside(e->present, k);
}

bool Membership::joins_at(const std::string& name, std::int64_t k) const {
  const Entry* e = find(name);
  if (!e) return false;
  for (const auto& interval : e->present) {
    if (interval.first == k) return true;
  }
  return false;
}

const std::string& Membership::active_at(std::int64_t k) const {
  const std::string* name = &kNone;
  for (const auto& [from, who] : active_) {
    if (from > k) break;
    name = &who;
  }
  return *name;
}

bool Membership::defines(const std::string& name) const { return find(name) != nullptr; }

int Membership::divider(const std::string& name) const {
  const Entry* e = find(name);
  return e ? e->divider : 1;
}

std::int64_t Membership::boundary_at_or_after(const std::string& name, std::int64_t k) const {
  const std::int64_t d = divider(name);
  return (k + d - 1) / d * d;
}

std::vector<std::pair<std::int64_t, std::int64_t>> Membership::intervals(
    const std::string& name) const {
  const Entry* e = find(name);
  return e ? e->present : std::vector<std::pair<std::int64_t, std::int64_t>>{};
}

std::vector<std::string> Membership::names() const {
  std::vector<std::string> names;
  for (const Entry& e : entries_) names.push_back(e.name);
  return names;
}

}  // namespace fdisim::runtime
