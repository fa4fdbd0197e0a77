// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "diagnosis/mmae/model_variants.h"

namespace fdisim::diagnosis {

/// A failure pattern: which actuators (model inputs) and sensors (model outputs) have failed.
/// Empty = the no-failure hypothesis.
struct Hypothesis {
  std::vector<int> failed_actuators;
  std::vector<int> failed_sensors;

  int order() const { return static_cast<int>(failed_actuators.size() + failed_sensors.size()); }
  bool contains(const Hypothesis& single) const;
};

/// "no_failure", or the failed input/output names joined by '+'.
std::string hypothesis_name(const Hypothesis& h, const numerics::LinearModel& model);

/// The model of the failed plant under hard failures (Rupp Sec. 3.4): B columns of the failed
/// actuators and C rows of the failed sensors zeroed.
numerics::LinearModel hard_failure_model(const numerics::LinearModel& model, const Hypothesis& h);

/// no failure, each single failure (actuators then sensors), and if `dual` every pair of them
/// (Rupp Sec. 3.6, Fig. 29 "Level 1"), in a fixed order.
std::vector<Hypothesis> hypothesis_list(const std::vector<int>& actuators,
                                        const std::vector<int>& sensors, bool dual);

}  // namespace fdisim::diagnosis
