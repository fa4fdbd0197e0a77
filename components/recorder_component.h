// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/record/csv_writer.h"
#include "components/record/fdi_scoring.h"
#include "components/record/record_sink.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"
#include "runtime/component.h"

namespace fdisim::components {

/// Writes every topic to one CSV per topic (header row; t_s and step first). Consumes, all at
/// the same step and all optional: aircraft_state, surface_deflections, actuator_commands,
/// sensor_readings, fault_truth, redundant_sensor_readings, sensor_fault_truth, wind (every
/// rate_divider-th step) and fault_events (every step with an event: one row per event, so none
/// is lost to the divider; the component therefore runs at every base step). The files of the
/// topics the scenario may lack (redundant sensors, sensor faults, fault events, wind) exist
/// only when some component publishes them.
/// Also diagnosis/<name> of each diagnoser at every step the diagnoser runs, for its CSV.
/// Produces nothing (it does not enter the fingerprint). It scores nothing either: it hands
/// the rows the scoring reads (the flight, the verdicts) to a record::RecordSink as it writes
/// them (record/run_scoring.h does the scoring, in one process or over the files afterwards).
class RecorderComponent final : public runtime::Component {
 public:
  struct Params {
    std::string out_dir;             ///< empty: write no files
    std::int64_t dt_ns = 5'000'000;  ///< base step [ns]
    int record_divider = 1;          ///< the periodic files' rate divider
    std::vector<std::string> surface_names;
    /// Sensor names by sensor index: the 13 channel names, then the redundant sensors.
    std::vector<std::string> sensor_names;
    std::vector<std::string> redundant_columns;  ///< "<name>_<unit>" per redundant sensor
    struct Diagnoser {
      std::string name;
      std::vector<std::string> targets;  ///< Diagnoser::target_names()
      std::vector<std::string> signals;  ///< Diagnoser::signal_names()
    };
    std::vector<Diagnoser> diagnosers;
    std::vector<record::ScoredFault> faults;  ///< the scenario's, for the truth_target column
    record::RecordSink* sink = nullptr;       ///< nullptr: the rows go to the files only
  };

  explicit RecorderComponent(Params params);

  /// Its ports: `diagnosers` are the names of the diagnosis/<name> topics it records. The
  /// constructor declares the same from Params::diagnosers.
  static runtime::ComponentDecl declaration(const std::vector<std::string>& diagnosers);

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;
  void finish() override;

 private:
  std::unique_ptr<record::CsvWriter> open(const char* file, std::vector<std::string> columns);

  runtime::Input<msg::AircraftState> state_in_;
  runtime::Input<msg::SurfaceDeflections> surfaces_in_;
  runtime::Input<msg::ActuatorCommands> commands_in_;
  runtime::Input<msg::SensorReadings> readings_in_;
  runtime::Input<msg::FaultTruth> faults_in_;
  runtime::Input<msg::RedundantSensorReadings> redundant_in_;
  runtime::Input<msg::SensorFaultTruth> sensor_faults_in_;
  runtime::Input<msg::FaultEvents> events_in_;
  runtime::Input<msg::Wind> wind_in_;
  std::vector<runtime::Input<msg::Diagnosis>> diagnoses_in_;

  void record_periodic(std::int64_t k, std::int64_t t_ns);
  void record_events(std::int64_t k, std::int64_t t_ns);
  void record_diagnoses(std::int64_t k, std::int64_t t_ns);

  Params params_;
  std::unique_ptr<record::CsvWriter> state_csv_, surfaces_csv_, commands_csv_, readings_csv_,
      faults_csv_, redundant_csv_, sensor_faults_csv_, events_csv_, wind_csv_;
  std::vector<std::unique_ptr<record::CsvWriter>> diagnosis_csvs_;
  std::vector<record::FaultTruth> truths_;  // per diagnoser
};

}  // namespace fdisim::components
