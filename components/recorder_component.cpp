// SPDX-License-Identifier: MIT
#include "components/recorder_component.h"

#include <stdexcept>

#include "components/sample_checks.h"
#include "components/topics.h"
#include "plant/fault_events.h"
#include "plant/sensor_fault.h"
#include "plant/surface_fault.h"

namespace fdisim::components {
namespace {

using record::CsvWriter;

template <std::size_t N>
void add_all(CsvWriter& csv, const std::array<double, N>& values) {
  for (double v : values) csv.add(v);
}

std::vector<std::string> per_surface(const std::vector<std::string>& names, const char* suffix) {
  std::vector<std::string> columns;
  for (const std::string& n : names) columns.push_back(n + suffix);
  return columns;
}

}  // namespace

namespace {

std::vector<std::string> diagnoser_names(const RecorderComponent::Params& p) {
  std::vector<std::string> names;
  for (const auto& d : p.diagnosers) names.push_back(d.name);
  return names;
}

}  // namespace

// At every base step: a divider would lose fault events and the verdicts of faster diagnosers.
RecorderComponent::RecorderComponent(Params params)
    : Component(declaration(diagnoser_names(params))), params_(std::move(params)) {
  if (params_.record_divider < 1) throw std::invalid_argument("recorder.rate_divider must be >= 1");
  for (const Params::Diagnoser& d : params_.diagnosers)
    truths_.emplace_back(params_.faults, d.targets);
}

runtime::ComponentDecl RecorderComponent::declaration(const std::vector<std::string>& diagnosers) {
  using runtime::Edge;
  using runtime::Need;
  runtime::ComponentDecl d{"recorder", 1};
  d.writes_files = true;
  d.input<msg::AircraftState>(topics::kAircraftState, Edge::same_step, Need::optional);
  d.input<msg::SurfaceDeflections>(topics::kSurfaceDeflections, Edge::same_step, Need::optional);
  d.input<msg::ActuatorCommands>(topics::kActuatorCommands, Edge::same_step, Need::optional);
  d.input<msg::SensorReadings>(topics::kSensorReadings, Edge::same_step, Need::optional);
  d.input<msg::FaultTruth>(topics::kFaultTruth, Edge::same_step, Need::optional);
  d.input<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings, Edge::same_step,
                                        Need::optional);
  d.input<msg::SensorFaultTruth>(topics::kSensorFaultTruth, Edge::same_step, Need::optional);
  d.input<msg::FaultEvents>(topics::kFaultEvents, Edge::same_step, Need::optional);
  d.input<msg::Wind>(topics::kWind, Edge::same_step, Need::optional);
  for (const std::string& name : diagnosers) {
    d.input<msg::Diagnosis>(topics::diagnosis(name), Edge::same_step);
  }
  return d;
}

std::unique_ptr<CsvWriter> RecorderComponent::open(const char* file,
                                                   std::vector<std::string> columns) {
  if (params_.out_dir.empty()) return nullptr;
  return std::make_unique<CsvWriter>(params_.out_dir + "/" + file, columns);
}

void RecorderComponent::connect(runtime::Ports& ports) {
  state_in_ = ports.input<msg::AircraftState>(topics::kAircraftState);
  surfaces_in_ = ports.input<msg::SurfaceDeflections>(topics::kSurfaceDeflections);
  commands_in_ = ports.input<msg::ActuatorCommands>(topics::kActuatorCommands);
  readings_in_ = ports.input<msg::SensorReadings>(topics::kSensorReadings);
  faults_in_ = ports.input<msg::FaultTruth>(topics::kFaultTruth);
  redundant_in_ = ports.input<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings);
  sensor_faults_in_ = ports.input<msg::SensorFaultTruth>(topics::kSensorFaultTruth);
  events_in_ = ports.input<msg::FaultEvents>(topics::kFaultEvents);
  wind_in_ = ports.input<msg::Wind>(topics::kWind);

  const auto& names = params_.surface_names;
  state_csv_ = open(record::kAircraftStateFile,
                    {"north_m",   "east_m",       "down_m",    "u_mps",    "v_mps",     "w_mps",
                     "qw",        "qx",           "qy",        "qz",       "p_radps",   "q_radps",
                     "r_radps",   "roll_rad",     "pitch_rad", "yaw_rad",  "fx_B_mps2", "fy_B_mps2",
                     "fz_B_mps2", "airspeed_mps", "alpha_rad", "beta_rad", "altitude_m"});
  std::vector<std::string> columns = per_surface(names, "_rad");
  columns.push_back("throttle");
  surfaces_csv_ = open("surface_deflections.csv", columns);
  columns = per_surface(names, "_cmd_rad");
  columns.push_back("throttle_cmd");
  commands_csv_ = open("actuator_commands.csv", columns);
  readings_csv_ =
      open("sensor_readings.csv", {"gyro_p_radps", "gyro_q_radps", "gyro_r_radps", "accel_x_mps2",
                                   "accel_y_mps2", "accel_z_mps2", "airspeed_mps", "alpha_rad",
                                   "beta_rad", "roll_rad", "pitch_rad", "yaw_rad", "altitude_m"});
  columns = per_surface(names, "_faulty");
  for (const std::string& c : per_surface(names, "_fault_kind")) columns.push_back(c);
  for (const std::string& c : per_surface(names, "_effectiveness")) columns.push_back(c);
  columns.push_back("active_faults");
  faults_csv_ = open("fault_truth.csv", columns);
  // The files of the optional topics exist only when a component publishes them (the
  // dataflow is complete before connect(), so connected() says so).
  if (redundant_in_.connected()) {
    redundant_csv_ = open("redundant_sensor_readings.csv", params_.redundant_columns);
  }
  if (sensor_faults_in_.connected()) {
    columns = per_surface(params_.sensor_names, "_fault_kind");
    for (const std::string& c : per_surface(params_.sensor_names, "_fault_error")) {
      columns.push_back(c);
    }
    columns.push_back("active_faults");
    sensor_faults_csv_ = open("sensor_fault_truth.csv", columns);
  }
  if (events_in_.connected()) {
    events_csv_ =
        open("fault_events.csv", {"fault_index", "target_type", "target", "kind", "event"});
  }
  if (wind_in_.connected()) {
    wind_csv_ =
        open("wind.csv", {"wind_north_mps", "wind_east_mps", "wind_down_mps", "gust_north_mps",
                          "gust_east_mps", "gust_down_mps", "ug_B_mps", "vg_B_mps", "wg_B_mps",
                          "pg_B_radps", "qg_B_radps", "rg_B_radps", "inputs_valid"});
  }
  diagnoses_in_.clear();
  diagnosis_csvs_.clear();
  for (const Params::Diagnoser& d : params_.diagnosers) {
    diagnoses_in_.push_back(ports.input<msg::Diagnosis>(topics::diagnosis(d.name)));
    columns = {"fault_detected", "isolated", "under_test", "truth_target"};
    columns.insert(columns.end(), d.signals.begin(), d.signals.end());
    diagnosis_csvs_.push_back(open(record::diagnosis_file(d.name).c_str(), columns));
  }
}

void RecorderComponent::record_diagnoses(std::int64_t k, std::int64_t t_ns) {
  for (std::size_t i = 0; i < diagnoses_in_.size(); ++i) {
    const msg::Diagnosis* d = diagnoses_in_[i].at(k);
    if (!d || static_cast<std::int64_t>(d->header().step()) != k)
      continue;  // not a step of its own
    // Checked where every diagnoser's samples meet, an external member's too (issue 24).
    const Params::Diagnoser& spec = params_.diagnosers[i];
    require_sound(name(), k, topics::diagnosis(spec.name),
                  first_invalid_field(*d, static_cast<int>(spec.targets.size()), spec.signals));
    if (params_.sink) {
      params_.sink->verdict(params_.diagnosers[i].name, k, t_ns, d->fault_detected(),
                            d->isolated_target());
    }
    if (CsvWriter* csv = diagnosis_csvs_[i].get()) {
      csv->begin_row(t_ns, k);
      csv->add(static_cast<std::int64_t>(d->fault_detected() ? 1 : 0));
      csv->add(static_cast<std::int64_t>(d->isolated_target()));
      csv->add(static_cast<std::int64_t>(d->under_test()));
      csv->add(static_cast<std::int64_t>(truths_[i].target_at(t_ns)));
      for (std::size_t j = 0; j < params_.diagnosers[i].signals.size(); ++j)
        csv->add(d->signals()[j]);
      csv->end_row();
    }
  }
}

void RecorderComponent::step(std::int64_t k) {
  const std::int64_t t_ns = k * params_.dt_ns;
  record_events(k, t_ns);
  record_diagnoses(k, t_ns);
  if (k % params_.record_divider == 0) record_periodic(k, t_ns);
}

void RecorderComponent::record_events(std::int64_t k, std::int64_t t_ns) {
  if (!events_csv_) return;
  const msg::FaultEvents* e = events_in_.at(k);
  if (e == nullptr) return;
  for (std::size_t i = 0; i < e->count(); ++i) {
    const bool sensor = e->target()[i] == static_cast<std::uint8_t>(plant::FaultTarget::sensor);
    const std::size_t target = e->target_index()[i];
    const std::vector<std::string>& names = sensor ? params_.sensor_names : params_.surface_names;
    events_csv_->begin_row(t_ns, k);
    events_csv_->add(static_cast<std::int64_t>(e->fault_index()[i]));
    events_csv_->add(std::string(sensor ? "sensor" : "surface"));
    events_csv_->add(target < names.size() ? names[target] : std::to_string(target));
    events_csv_->add(std::string(
        sensor
            ? plant::sensor_fault_kind_name(static_cast<plant::SensorFaultKind>(e->kind()[i]))
            : plant::surface_fault_kind_name(static_cast<plant::SurfaceFaultKind>(e->kind()[i]))));
    events_csv_->add(std::string(e->began()[i] ? "began" : "ended"));
    events_csv_->end_row();
  }
}

void RecorderComponent::record_periodic(std::int64_t k, std::int64_t t_ns) {
  if (const msg::AircraftState* s = state_in_.at(k)) {
    if (params_.sink) {
      params_.sink->flight(k, t_ns, -s->position_N_m()[2], s->airspeed_mps(), s->euler_rad()[0],
                           s->euler_rad()[2], s->euler_rad()[1]);
    }
    if (state_csv_) {
      CsvWriter& csv = *state_csv_;
      csv.begin_row(t_ns, k);
      add_all(csv, s->position_N_m());
      add_all(csv, s->velocity_B_mps());
      add_all(csv, s->q_NB());
      add_all(csv, s->omega_B_radps());
      add_all(csv, s->euler_rad());
      add_all(csv, s->specific_force_B_mps2());
      csv.add(s->airspeed_mps());
      csv.add(s->alpha_rad());
      csv.add(s->beta_rad());
      csv.add(-s->position_N_m()[2]);
      csv.end_row();
    }
  }
  if (surfaces_csv_) {
    if (const msg::SurfaceDeflections* d = surfaces_in_.at(k)) {
      surfaces_csv_->begin_row(t_ns, k);
      for (int i = 0; i < d->count(); ++i) surfaces_csv_->add(d->deflection_rad()[i]);
      surfaces_csv_->add(d->throttle());
      surfaces_csv_->end_row();
    }
  }
  if (commands_csv_) {
    if (const msg::ActuatorCommands* c = commands_in_.at(k)) {
      commands_csv_->begin_row(t_ns, k);
      for (int i = 0; i < c->count(); ++i) commands_csv_->add(c->command_rad()[i]);
      commands_csv_->add(c->throttle_cmd());
      commands_csv_->end_row();
    }
  }
  if (readings_csv_) {
    if (const msg::SensorReadings* r = readings_in_.at(k)) {
      CsvWriter& csv = *readings_csv_;
      csv.begin_row(t_ns, k);
      add_all(csv, r->gyro_B_radps());
      add_all(csv, r->accel_B_mps2());
      csv.add(r->airspeed_mps());
      csv.add(r->alpha_rad());
      csv.add(r->beta_rad());
      add_all(csv, r->euler_rad());
      csv.add(r->altitude_m());
      csv.end_row();
    }
  }
  if (faults_csv_) {
    if (const msg::FaultTruth* f = faults_in_.at(k)) {
      faults_csv_->begin_row(t_ns, k);
      for (int i = 0; i < f->count(); ++i) {
        faults_csv_->add(static_cast<std::int64_t>(f->surface_faulty()[i] ? 1 : 0));
      }
      for (int i = 0; i < f->count(); ++i) {
        faults_csv_->add(static_cast<std::int64_t>(f->surface_fault_kind()[i]));
      }
      for (int i = 0; i < f->count(); ++i) faults_csv_->add(f->surface_effectiveness()[i]);
      faults_csv_->add(static_cast<std::int64_t>(f->active_faults()));
      faults_csv_->end_row();
    }
  }
  if (redundant_csv_) {
    if (const msg::RedundantSensorReadings* r = redundant_in_.at(k)) {
      redundant_csv_->begin_row(t_ns, k);
      for (std::size_t i = 0; i < r->count(); ++i) redundant_csv_->add(r->value()[i]);
      redundant_csv_->end_row();
    }
  }
  if (sensor_faults_csv_) {
    if (const msg::SensorFaultTruth* f = sensor_faults_in_.at(k)) {
      sensor_faults_csv_->begin_row(t_ns, k);
      for (std::size_t i = 0; i < f->count(); ++i) {
        sensor_faults_csv_->add(static_cast<std::int64_t>(f->fault_kind()[i]));
      }
      for (std::size_t i = 0; i < f->count(); ++i) sensor_faults_csv_->add(f->fault_error()[i]);
      sensor_faults_csv_->add(static_cast<std::int64_t>(f->active_faults()));
      sensor_faults_csv_->end_row();
    }
  }
  if (wind_csv_) {
    if (const msg::Wind* w = wind_in_.at(k)) {
      CsvWriter& csv = *wind_csv_;
      csv.begin_row(t_ns, k);
      add_all(csv, w->wind_N_mps());
      add_all(csv, w->gust_N_mps());
      add_all(csv, w->linear_turbulence_B_mps());
      add_all(csv, w->turbulence_rates_B_radps());
      csv.add(static_cast<std::int64_t>(w->inputs_valid() ? 1 : 0));
      csv.end_row();
    }
  }
}

void RecorderComponent::finish() {
  for (auto* csv : {&state_csv_, &surfaces_csv_, &commands_csv_, &readings_csv_, &faults_csv_,
                    &redundant_csv_, &sensor_faults_csv_, &events_csv_, &wind_csv_}) {
    if (*csv) (*csv)->close();
  }
  for (auto& csv : diagnosis_csvs_) {
    if (csv) csv->close();
  }
}

}  // namespace fdisim::components
