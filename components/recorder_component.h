// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/record/csv_writer.h"
#include "components/record/fdi_scoring.h"
#include "components/record/flight_metrics.h"
#include "runtime/component.h"
#include "runtime/membership.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"

namespace fdisim::components {

/// Writes every topic to one CSV per topic (header row; t_s and step first) and keeps the
/// flight metrics of the summary. Consumes, all at the same step and all optional:
/// aircraft_state, surface_deflections, actuator_commands, sensor_readings, fault_truth,
/// redundant_sensor_readings, sensor_fault_truth, wind (every rate_divider-th step) and
/// fault_events (every step with an event: one row per event, so none is lost to the
/// divider; the component therefore runs at every base step).
/// Also diagnosis.<name> of each diagnoser at every step the diagnoser runs, for its CSV and
/// its FDI scores (scoring must see every verdict).
/// Produces nothing (it does not enter the fingerprint).
class RecorderComponent final : public runtime::Component {
 public:
  struct Params {
    std::string out_dir;                  ///< empty: keep metrics only, write no files
    std::int64_t dt_ns = 5'000'000;       ///< base step [ns]
    std::vector<std::string> surface_names;
    /// Sensor names by sensor index: the 13 channel names, then the redundant sensors.
    std::vector<std::string> sensor_names;
    std::vector<std::string> redundant_columns;  ///< "<name>_<unit>" per redundant sensor
    // Which optional topics the scenario produces (their files are written only then).
    bool has_redundant_sensors = false;
    bool has_sensor_faults = false;
    bool has_fault_events = false;
    bool has_wind = false;
    record::FlightMetrics metrics;        ///< reference and transient set by the caller
    struct Diagnoser {
      std::string name;
      std::string kind;
      std::vector<std::string> targets;   ///< Diagnoser::target_names()
      std::vector<std::string> signals;   ///< Diagnoser::signal_names()
    };
    std::vector<Diagnoser> diagnosers;
    std::vector<record::ScoredFault> faults;  ///< the scenario's, for scoring
  };

  RecorderComponent(Params params, int rate_divider);

  /// With a membership, a diagnoser that joins again after an absence starts a new alarm run
  /// in its scorer (its CSV has rows only at the steps it ran: the sample of its own step).
  void set_membership(const runtime::Membership* membership) { membership_ = membership; }

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;
  void finish() override;

  const record::FlightMetrics& metrics() const { return params_.metrics; }
  /// One scorer per diagnoser, in Params::diagnosers order.
  const std::vector<record::FdiScorer>& scores() const { return scorers_; }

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
  const runtime::Membership* membership_ = nullptr;
  int record_divider_;
  std::unique_ptr<record::CsvWriter> state_csv_, surfaces_csv_, commands_csv_, readings_csv_,
      faults_csv_, redundant_csv_, sensor_faults_csv_, events_csv_, wind_csv_;
  std::vector<std::unique_ptr<record::CsvWriter>> diagnosis_csvs_;
  std::vector<record::FdiScorer> scorers_;
};

}  // namespace fdisim::components
