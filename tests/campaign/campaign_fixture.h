// SPDX-License-Identifier: MIT
// A tiny campaign in a temp folder: 4 s flights of the SMAC-FDI aircraft with SMAC-FDI at
// 50 Hz, surface and sensor fault classes and a fault-free one.
#pragma once

#include <string>

#include "tests/support/temp_dir.h"

namespace fdisim::testing {

inline std::string tiny_base_yaml(const std::string& extra_diagnosers = "") {
  return std::string("name: tiny-base\naircraft: ") + FDISIM_SOURCE_DIR +
         "/deploy/aircraft/smac-fdi.yaml\n"
         "duration_s: 4\nbase_rate_hz: 200\nseed: 1\n"
         "initial:\n  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}\n"
         "components:\n  plant: {}\n  sensors: {noise: true}\n  autopilot: {}\n"
         "  recorder: {rate_divider: 4}\n"
         "wind:\n  dryden: {intensity: light}\n"
         "diagnosers:\n"
         "  - {name: smac, kind: smac_fdi, rate_hz: 50, params: {torque_factor: 0.75, arm_s: "
         "0.5}}\n" +
         extra_diagnosers;
}

inline std::string tiny_campaign_yaml(int runs, const std::string& extra = "") {
  return "name: tiny\nbase: base.yaml\nruns: " + std::to_string(runs) +
         "\nseed: 7\n"
         "dispersions:\n"
         "  wind: {intensity: [light, moderate]}\n"
         "  faults:\n"
         "    - {class: aileron-stuck, targets: [aileron1, aileron2], kind: stuck, magnitude: [3, "
         "6],"
         " random_sign: true, start_s: [1.0, 2.0]}\n"
         "    - {class: gyro-bias, targets: [p, q], kind: bias, magnitude: [5, 10], start_s: 1.5,"
         " duration_s: [1, 1.5]}\n"
         "    - {class: fault-free, kind: none}\n" +
         extra;
}

/// Writes base.yaml and campaign.yaml into dir; returns the campaign's path.
inline std::string write_tiny_campaign(const TempDir& dir, int runs,
                                       const std::string& base_extra = "",
                                       const std::string& campaign_extra = "") {
  dir.write("base.yaml", tiny_base_yaml(base_extra));
  return dir.write("campaign.yaml", tiny_campaign_yaml(runs, campaign_extra));
}

}  // namespace fdisim::testing
