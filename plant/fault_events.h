// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

namespace fdisim::plant {

/// What a fault acts on.
enum class FaultTarget : std::uint8_t {
  surface = 0,  ///< target_index into model::AircraftParams::surfaces
  sensor = 1,   ///< target_index is a sensor index (plant/sensor_fault.h)
};

/// A scheduled fault, as scored: its position in the scenario's `faults:` list, its target,
/// its kind code (SurfaceFaultKind or SensorFaultKind, per target) and its window of base
/// steps [start_step, end_step), end_step = INT64_MAX when it never ends.
struct FaultWindow {
  int index = 0;
  FaultTarget target = FaultTarget::surface;
  int target_index = 0;
  std::uint8_t kind = 0;
  std::int64_t start_step = 0;
  std::int64_t end_step = INT64_MAX;
};

/// A fault beginning (its first active step) or ending (its first inactive step) at a step.
struct FaultEvent {
  int index = 0;
  FaultTarget target = FaultTarget::surface;
  int target_index = 0;
  std::uint8_t kind = 0;
  bool began = true;  ///< false: ended
};

/// At most this many events at one step (the scenario reader refuses more).
inline constexpr int kMaxFaultEventsPerStep = 16;

/// The fault events of each step, from the schedule: ground truth for scoring detection
/// (delay from `began`) and isolation (target). Events of a step come in list order, every
/// `ended` before every `began`, so a fault that ends where another begins reads in order.
/// The events are those of the schedule: a sensor that runs at a divider first shows a fault
/// at its first step at or after `began`.
class FaultEventSchedule {
 public:
  struct Params {
    std::vector<FaultWindow> windows;
  };

  explicit FaultEventSchedule(Params params);  // validates; throws std::invalid_argument

  /// The events at step k (empty at most steps). Any order of k is allowed.
  const std::vector<FaultEvent>& step(std::int64_t k);

  const Params& params() const { return params_; }

 private:
  Params params_;
  std::vector<FaultEvent> events_;
};

}  // namespace fdisim::plant
