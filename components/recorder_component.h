// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/record/csv_writer.h"
#include "components/record/fdi_scoring.h"
#include "components/record/flight_metrics.h"
#include "components/runtime/component.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"

namespace fdisim::components {

/// Writes every topic to one CSV per topic (header row; t_s and step first) and keeps the
/// flight metrics and the FDI scores of the summary. Consumes, all at the same step and all
/// optional: aircraft_state, surface_deflections, actuator_commands, sensor_readings,
/// fault_truth (rows every `record_divider` steps) and diagnosis.<name> of each diagnoser (every
/// step the diagnoser runs: scoring must see them all). Runs at every base step. Produces
/// nothing (it does not enter the fingerprint).
class RecorderComponent final : public runtime::Component {
 public:
  struct Params {
    std::string out_dir;                  ///< empty: keep metrics only, write no files
    std::int64_t dt_ns = 5'000'000;       ///< base step [ns]
    std::vector<std::string> surface_names;
    record::FlightMetrics metrics;        ///< reference and transient set by the caller
    int record_divider = 4;               ///< flight CSV rows at k % record_divider == 0
    struct Diagnoser {
      std::string name;
      std::string kind;
      std::vector<std::string> targets;   ///< Diagnoser::target_names()
      std::vector<std::string> signals;   ///< Diagnoser::signal_names()
    };
    std::vector<Diagnoser> diagnosers;
    std::vector<record::ScoredFault> faults;  ///< the scenario's, for scoring
  };

  explicit RecorderComponent(Params params);

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;
  void finish() override;

  const record::FlightMetrics& metrics() const { return params_.metrics; }
  /// One scorer per diagnoser, in Params::diagnosers order.
  const std::vector<record::FdiScorer>& scores() const { return scorers_; }

 private:
  std::unique_ptr<record::CsvWriter> open(const char* file, std::vector<std::string> columns);
  void record_diagnoses(std::int64_t k, std::int64_t t_ns);

  runtime::Input<msg::AircraftState> state_in_;
  runtime::Input<msg::SurfaceDeflections> surfaces_in_;
  runtime::Input<msg::ActuatorCommands> commands_in_;
  runtime::Input<msg::SensorReadings> readings_in_;
  runtime::Input<msg::FaultTruth> faults_in_;
  std::vector<runtime::Input<msg::Diagnosis>> diagnoses_in_;

  Params params_;
  std::unique_ptr<record::CsvWriter> state_csv_, surfaces_csv_, commands_csv_, readings_csv_,
      faults_csv_;
  std::vector<std::unique_ptr<record::CsvWriter>> diagnosis_csvs_;
  std::vector<record::FdiScorer> scorers_;
};

}  // namespace fdisim::components
