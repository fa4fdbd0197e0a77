// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/hypothesis.h"

#include <algorithm>

namespace fdisim::diagnosis {

using numerics::LinearModel;

bool Hypothesis::contains(const Hypothesis& single) const {
  const auto has = [](const std::vector<int>& set, const std::vector<int>& sub) {
    return std::all_of(sub.begin(), sub.end(),
                       [&set](int i) { return std::find(set.begin(), set.end(), i) != set.end(); });
  };
  return has(failed_actuators, single.failed_actuators) &&
         has(failed_sensors, single.failed_sensors);
}

std::string hypothesis_name(const Hypothesis& h, const LinearModel& model) {
  if (h.order() == 0) return "no_failure";
  std::string name;
  for (int i : h.failed_actuators) {
    name += (name.empty() ? "" : "+") + model.input_names.at(static_cast<std::size_t>(i));
  }
  for (int i : h.failed_sensors) {
    name += (name.empty() ? "" : "+") + model.output_names.at(static_cast<std::size_t>(i));
  }
  return name;
}

LinearModel hard_failure_model(const LinearModel& model, const Hypothesis& h) {
  LinearModel m = model;
  for (int i : h.failed_actuators) m = with_failed_actuator(m, i);
  for (int i : h.failed_sensors) m = with_failed_sensor(m, i);
  return m;
}

std::vector<Hypothesis> hypothesis_list(const std::vector<int>& actuators,
                                        const std::vector<int>& sensors, bool dual) {
  std::vector<Hypothesis> singles;
  for (int i : actuators) singles.push_back(Hypothesis{{i}, {}});
  for (int i : sensors) singles.push_back(Hypothesis{{}, {i}});
  std::vector<Hypothesis> list{Hypothesis{}};
  list.insert(list.end(), singles.begin(), singles.end());
  if (dual) {
    for (std::size_t a = 0; a < singles.size(); ++a) {
      for (std::size_t b = a + 1; b < singles.size(); ++b) {
        Hypothesis pair = singles[a];
        pair.failed_actuators.insert(pair.failed_actuators.end(),
                                     singles[b].failed_actuators.begin(),
                                     singles[b].failed_actuators.end());
        pair.failed_sensors.insert(pair.failed_sensors.end(), singles[b].failed_sensors.begin(),
                                   singles[b].failed_sensors.end());
        list.push_back(pair);
      }
    }
  }
  return list;
}

}  // namespace fdisim::diagnosis
