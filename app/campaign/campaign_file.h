// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/scenario.h"

// The campaign file (docs/CAMPAIGNS.md): a base scenario, a run count, a seed and the
// dispersions every run draws its faults, wind and model error from.
namespace fdisim::campaign {

/// A closed range [min, max]; min == max is a fixed value.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

/// One fault class: which targets, which kind, and the ranges its parameters are drawn from.
struct FaultClass {
  std::string name;                  ///< `class:` (a plain name)
  std::vector<std::string> targets;  ///< surfaces or sensors (all of one sort); empty for none
  bool sensor = false;               ///< the targets are sensors
  std::string kind;                  ///< a fault kind of docs/SCENARIO.md, or "none" (fault-free)
  std::string magnitude_key;         ///< the fault key `magnitude` fills (angle_deg, value, ...)
  std::optional<Range> magnitude;    ///< in that key's file units
  /// The key the sign picks a name of (hard_over's `to`: max, min); "" none.
  std::string sign_key;
  std::vector<std::string> sign_names;  ///< positive: [0], negative: [1]
  bool random_sign = false;             ///< magnitude (or the sign key's name) gets a random sign
  Range start_s;
  std::optional<Range> duration_s;  ///< absent: the fault lasts to the end of the run
  double weight = 1.0;              ///< relative probability of the class
  int line = 0;                     ///< in the campaign file (messages)
};

/// How the wind's turbulence is dispersed (absent: the base scenario's wind as it is).
struct WindDispersion {
  std::vector<std::string> intensities;      ///< draw one of light, moderate, severe
  std::optional<Range> wind_speed_20ft_mps;  ///< or draw W20 uniformly
};

struct Campaign {
  std::string name;
  std::string path;       ///< the campaign file as given
  std::string file_hash;  ///< FNV-1a 64 of the file's bytes, 16 hex digits
  std::string base_path;  ///< the base scenario, resolved against the campaign's folder
  int runs = 0;
  std::uint64_t seed = 0;
  bool draw_seed = true;  ///< each run draws its scenario seed (noise, turbulence)
  std::vector<FaultClass> classes;
  std::optional<WindDispersion> wind;
  std::optional<Range> model_uncertainty;  ///< sets params.model_uncertainty where present
  /// The base scenario, validated, with the campaign's `diagnosers:` (if given) in place of
  /// its own (their relative paths resolve against the base scenario's folder).
  config::Scenario base;
};

/// Reads and validates a campaign file and its base scenario. Every fault class is checked
/// against the base (targets exist, kinds and magnitudes accepted by the scenario reader at
/// both ends of their ranges, the fault fits in the run). Throws config::ConfigError
/// (file:line:column: key path: what was expected).
Campaign load_campaign(const std::string& path);

/// FNV-1a 64 of a byte string as 16 lowercase hex digits.
std::string fnv1a_hex(const std::string& bytes);

}  // namespace fdisim::campaign
