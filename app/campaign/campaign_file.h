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
  /// A failure that stays (`persistent: true`, no duration_s): with faults_per_run it lasts
  /// to the run's end, not its window's, and no later window draws its target again.
  bool persistent = false;
  double weight = 1.0;  ///< relative probability of the class
  int line = 0;         ///< in the campaign file (messages)
};

/// How the wind's turbulence is dispersed (absent: the base scenario's wind as it is).
struct WindDispersion {
  std::vector<std::string> intensities;      ///< draw one of none, light, moderate, severe
  std::optional<Range> wind_speed_20ft_mps;  ///< or draw W20 uniformly
  /// Probability that a run keeps the base's discrete gusts (wind.gusts); absent: always.
  std::optional<double> gust_probability;
};

/// A whole number drawn uniformly from {min, ..., max}.
struct CountRange {
  int min = 1;
  int max = 1;
};

/// `diagnoser_model_error`: the diagnosers' own aircraft models dispersed around the model
/// each starts from (its own `aircraft:`, else the truth's); the plant's model is never changed.
struct ModelErrorDispersion {
  double relative = 0.0;                ///< each factor uniform in [1 - relative, 1 + relative]
  std::vector<std::string> terms;       ///< diagnoser_model_error.h names; all when not given
  std::vector<std::string> diagnosers;  ///< of the base; every one when not given
};

/// The flight-envelope dispersions (docs/CAMPAIGNS.md, Envelope dispersions). Each absent one
/// leaves the base's value; they draw from a stream of their own (campaign_draw.h).
struct EnvelopeDispersion {
  std::optional<Range> airspeed_mps;  ///< trim airspeed (and the autopilot's reference)
  std::optional<Range> altitude_m;    ///< trim altitude
  std::optional<Range> duration_s;    ///< run length
  /// Several faults per flight: the run is cut into n equal windows, one fault class drawn
  /// for each; a class's start_s and duration_s then count from its window's start.
  std::optional<CountRange> faults_per_run;
  std::optional<ModelErrorDispersion> model_error;
};

/// One envelope cell dimension (`cells.by`): a per-run value, binned by edges when numeric.
struct CellAxis {
  std::string name;           ///< airspeed_mps, altitude_m, duration_s, turbulence, faults
  std::vector<double> edges;  ///< ascending, >= 2 for a numeric axis; empty for a category
};

/// One acceptance criterion (`criteria:`), judged per cell and diagnoser
/// (campaign_criteria.h).
struct Criterion {
  std::string key;                      ///< e.g. max_false_alarms_per_hour, p95_isolation_s
  double limit = 0.0;                   ///< the figure must be <= (max_, pNN_) or >= (min_) it
  double percentile = 0.0;              ///< pNN_ keys: NN / 100
  std::string fault_class;              ///< "all" or a class of the campaign
  std::vector<std::string> diagnosers;  ///< empty: every diagnoser
  /// Judged on the runs of these turbulence levels only (none, light, moderate, severe);
  /// empty: every run. Limits that differ with the turbulence are several entries.
  std::vector<std::string> turbulence;
  int line = 0;
};

/// What a campaign is for and how it is judged: held-out discipline, cells and criteria.
struct Judgement {
  std::string purpose;  ///< "tuning", "validation" or "" (not stated)
  /// A validation campaign's tuning campaigns (`held_out_from`, as written): load_campaign
  /// refuses one that is not `purpose: tuning` or has this campaign's seed.
  std::vector<std::string> held_out_from;
  std::vector<CellAxis> cells;
  std::vector<Criterion> criteria;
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
  EnvelopeDispersion envelope;
  Judgement judgement;
  /// `autopilot_twin: true` (a base with components.mrac): every run is flown a second time
  /// without the MRAC, the plain autopilot flying the elevators, for the tracking comparison.
  bool autopilot_twin = false;
  std::string file_text;  ///< the campaign file's bytes (kept in the database)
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
