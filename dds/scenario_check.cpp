// SPDX-License-Identifier: MIT
#include "dds/scenario_check.h"

namespace fdisim::dds {

std::string run_id_text(const config::Scenario& scenario) {
  if (scenario.diagnoser_changes.empty()) return config::to_yaml(scenario);
  config::Scenario without = scenario;
  without.diagnoser_changes.clear();
  return config::to_yaml(without);
}

}  // namespace fdisim::dds
