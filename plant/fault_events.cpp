// SPDX-License-Identifier: MIT
#include "plant/fault_events.h"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace fdisim::plant {
namespace {

FaultEventSchedule::Params validated(FaultEventSchedule::Params p) {
  std::map<std::int64_t, int> per_step;  // ordered: the first offending step is reported
  for (std::size_t i = 0; i < p.windows.size(); ++i) {
    const FaultWindow& w = p.windows[i];
    const std::string field = "fault_events.windows[" + std::to_string(i) + "]";
    if (w.start_step < 0) throw std::invalid_argument(field + ".start_step must be >= 0");
    if (w.end_step <= w.start_step) {
      throw std::invalid_argument(field + ".end_step must be > start_step");
    }
    if (w.target_index < 0) throw std::invalid_argument(field + ".target_index must be >= 0");
    ++per_step[w.start_step];
    if (w.end_step != INT64_MAX) ++per_step[w.end_step];
  }
  for (const auto& [step, count] : per_step) {
    if (count > kMaxFaultEventsPerStep) {
      throw std::invalid_argument("fault_events: at most " +
                                  std::to_string(kMaxFaultEventsPerStep) +
                                  " faults may begin or end at one step, found " +
                                  std::to_string(count) + " at step " + std::to_string(step));
    }
  }
  return p;
}

FaultEvent event_of(const FaultWindow& w, bool began) {
  return FaultEvent{w.index, w.target, w.target_index, w.kind, began};
}

}  // namespace

FaultEventSchedule::FaultEventSchedule(Params params) : params_(validated(std::move(params))) {
  events_.reserve(static_cast<std::size_t>(kMaxFaultEventsPerStep));
}

const std::vector<FaultEvent>& FaultEventSchedule::step(std::int64_t k) {
  events_.clear();
  for (const FaultWindow& w : params_.windows) {
    if (w.end_step == k) events_.push_back(event_of(w, false));
  }
  for (const FaultWindow& w : params_.windows) {
    if (w.start_step == k) events_.push_back(event_of(w, true));
  }
  return events_;
}

}  // namespace fdisim::plant
