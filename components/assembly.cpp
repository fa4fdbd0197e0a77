// SPDX-License-Identifier: MIT
#include "components/assembly.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "components/autopilot_component.h"
#include "components/block_params.h"
#include "components/diagnoser_component.h"
#include "components/mrac_component.h"
#include "components/plant_component.h"
#include "components/recorder_component.h"
#include "components/sensors_component.h"
#include "config/diagnoser_kinds.h"
#include "config/diagnosers/external_kind.h"
#include "control/mrac/pitch_design.h"
#include "model/rigid_body_state.h"

namespace fdisim::assembly {

std::vector<std::string> component_names(const config::Scenario& s) {
  std::vector<std::string> names{"plant"};
  for (const config::DiagnoserSpec& d : s.diagnosers) names.push_back(d.name);
  if (s.sensors.enabled) names.emplace_back("sensors");
  if (s.autopilot.enabled) names.emplace_back("autopilot");
  if (s.mrac.enabled) names.emplace_back("mrac");
  if (s.recorder.enabled) names.emplace_back("recorder");
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

void check_runs(const config::Scenario& s, const std::string& name) {
  const std::vector<std::string> known = component_names(s);
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("scenario '" + s.name + "' runs no component '" + name +
                              "' (it runs: " + list + ")");
}

const config::DiagnoserSpec* find_diagnoser(const config::Scenario& s, const std::string& name) {
  for (const config::DiagnoserSpec& d : s.diagnosers) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

bool excites(const config::DiagnoserSpec& d) {
  return config::find_diagnoser_kind(d.kind)->excites;
}

components::PlantComponent::PortOptions plant_ports(const config::Scenario& s) {
  components::PlantComponent::PortOptions o;
  o.fault_events = !s.faults.empty();
  o.wind = s.wind.enabled;
  o.mrac = s.mrac.enabled;
  for (const config::DiagnoserSpec& d : s.diagnosers) {
    if (excites(d)) o.excitation_sources.push_back(d.name);
  }
  return o;
}

std::vector<std::string> reconfiguration_sources(const config::Scenario& s) {
  std::vector<std::string> names;
  if (!s.autopilot.reconfigure) return names;
  for (const config::DiagnoserSpec& d : s.diagnosers) names.push_back(d.name);
  return names;
}

// The diagnosis/<name> topics the recorder records: every diagnoser's, then the MRAC's
// verdict-less one (its signals, written to diagnosis_mrac.csv).
std::vector<std::string> recorded_diagnoses(const config::Scenario& s) {
  std::vector<std::string> names;
  for (const config::DiagnoserSpec& d : s.diagnosers) names.push_back(d.name);
  if (s.mrac.enabled) names.emplace_back("mrac");
  return names;
}

std::vector<DiagnoserNames> names_of(const config::Scenario& s, const BuildContext& context) {
  return context.diagnoser_names ? *context.diagnoser_names : diagnoser_names(s, context.trim);
}

std::unique_ptr<components::MracComponent> make_mrac(const config::Scenario& s,
                                                     const model::TrimPoint& trim) {
  const config::MracConfig& m = s.mrac;
  components::MracComponent::Params p;
  p.group_surfaces = mrac_surfaces(s);
  const control::mrac::PitchDesign design = control::mrac::design_pitch_mrac(
      model::AircraftModel(s.aircraft), trim,
      {p.group_surfaces, m.P_m_roots, m.Lambda_roots, m.reduce_order});
  control::mrac::Mrac::Params& mp = p.mrac;
  mp.P_m = design.problem.P_m;
  mp.Lambda = design.problem.Lambda;
  mp.theta_initial = design.matching.theta() * (1.0 + m.initial_error);  // Rupp Fig. 11: +50 %
  mp.Gamma_diag = Eigen::VectorXd::Constant(mp.theta_initial.size(), m.Gamma);
  mp.gamma = m.gamma;
  mp.sign_kp = design.design_tf.high_frequency_gain() >= 0.0 ? 1.0 : -1.0;
  mp.adapt = m.adapt;
  mp.dead_zone = m.dead_zone_rad;
  mp.sigma = m.sigma;
  const auto& first_surface =
      s.aircraft.surfaces[static_cast<std::size_t>(p.group_surfaces.front())];
  if (m.projection) {
    const double trim_rad = trim.deflection_rad[p.group_surfaces.front()];
    const double travel =
        std::max(first_surface.max_rad - trim_rad, trim_rad - first_surface.min_rad);
    const control::mrac::ProjectionBox box =
        control::mrac::projection_box(design, m.projection_margin, travel);
    mp.theta_min = box.theta_min;
    mp.theta_max = box.theta_max;
  }
  mp.dt_s = static_cast<double>(s.dt_ns * m.rate_divider) * 1e-9;
  for (int i = 0; i < trim.deflection_rad.size(); ++i)
    p.trim_deflection_rad.push_back(trim.deflection_rad[i]);
  p.trim_pitch_rad = model::euler_321_rad(trim.state.q_NB).y();
  p.reference = m.reference;
  p.amplitude_rad = m.amplitude_rad;
  p.start_s = m.start_s;
  p.omega_radps = m.omega_radps;
  p.dt_ns = s.dt_ns;
  const auto& first = s.aircraft.surfaces[static_cast<std::size_t>(p.group_surfaces.front())];
  p.min_rad = first.min_rad;
  p.max_rad = first.max_rad;
  return std::make_unique<components::MracComponent>(std::move(p), m.rate_divider);
}

std::unique_ptr<runtime::Component> make_recorder(const config::Scenario& s,
                                                  const BuildContext& context) {
  components::RecorderComponent::Params p;
  p.out_dir = context.record_dir;
  p.dt_ns = s.dt_ns;
  p.record_divider = s.recorder.rate_divider;
  p.sink = context.record_sink;
  for (const auto& surface : s.aircraft.surfaces) p.surface_names.push_back(surface.name);
  for (const auto& name : model::kSensorChannelNames) p.sensor_names.emplace_back(name);
  for (const auto& extra : s.sensors.extra) {
    p.sensor_names.push_back(extra.name);
    const int channel = plant::sensor_index({}, extra.channel);
    p.redundant_columns.push_back(
        extra.name + "_" + model::sensor_channel_unit(static_cast<model::SensorChannel>(channel)));
  }
  if (!s.diagnosers.empty()) {
    for (const DiagnoserNames& d : names_of(s, context))
      p.diagnosers.push_back({d.name, d.targets, d.signals});
  }
  if (s.mrac.enabled)
    p.diagnosers.push_back({"mrac", {}, make_mrac(s, context.trim)->signal_names()});
  p.faults = scored_faults(s);
  return std::make_unique<components::RecorderComponent>(std::move(p));
}

std::unique_ptr<runtime::Component> make_autopilot(const config::Scenario& s,
                                                   const BuildContext& context) {
  std::optional<components::AutopilotComponent::Reconfiguration> reconfiguration;
  if (s.autopilot.reconfigure) {
    reconfiguration = components::AutopilotComponent::Reconfiguration{};  // Clang 14: not emplace()
    reconfiguration->membership = context.membership;
    if (!s.diagnosers.empty()) {
      for (const DiagnoserNames& d : names_of(s, context)) {
        components::AutopilotComponent::Reconfiguration::Source source{d.name, {}};
        for (const std::string& target : d.targets) {
          int surface = -1;
          for (std::size_t i = 0; i < s.aircraft.surfaces.size(); ++i) {
            if (s.aircraft.surfaces[i].name == target) surface = static_cast<int>(i);
          }
          source.target_surface.push_back(surface);
        }
        reconfiguration->sources.push_back(std::move(source));
      }
    }
  }
  return std::make_unique<components::AutopilotComponent>(setup::autopilot_params(s, context.trim),
                                                          s.autopilot.rate_divider,
                                                          std::move(reconfiguration));
}

}  // namespace

runtime::ComponentDecl declaration(const config::Scenario& s, const std::string& name) {
  check_runs(s, name);
  if (name == "plant") return components::PlantComponent::declaration(plant_ports(s), 1);
  if (const config::DiagnoserSpec* d = find_diagnoser(s, name)) {
    if (d->kind == config::kExternalKind) {
      return components::DiagnoserComponent::external_declaration(
          d->name, d->rate_divider, config::external_diagnoser(s, *d).inputs());
    }
    return components::DiagnoserComponent::declaration(d->name, d->rate_divider, excites(*d));
  }
  if (name == "sensors") {
    return components::SensorsComponent::declaration(setup::sensor_params(s),
                                                     s.sensors.rate_divider);
  }
  if (name == "mrac") return components::MracComponent::declaration(s.mrac.rate_divider);
  if (name == "autopilot") {
    return components::AutopilotComponent::declaration(s.autopilot.rate_divider,
                                                       reconfiguration_sources(s));
  }
  return components::RecorderComponent::declaration(recorded_diagnoses(s));
}

std::vector<runtime::ComponentDecl> declarations(const config::Scenario& s) {
  std::vector<runtime::ComponentDecl> all;
  for (const std::string& name : component_names(s)) all.push_back(declaration(s, name));
  return all;
}

std::unique_ptr<runtime::Component> make_component(const config::Scenario& s,
                                                   const BuildContext& context,
                                                   const std::string& name) {
  check_runs(s, name);
  if (name == "plant") {
    auto plant = std::make_unique<components::PlantComponent>(
        setup::plant_params(s, context.trim), 1, plant_ports(s), setup::fault_schedule_params(s),
        mrac_surfaces(s), s.test_inputs, s.dt_ns);
    plant->set_membership(context.membership);
    return plant;
  }
  if (const config::DiagnoserSpec* d = find_diagnoser(s, name)) {
    if (d->kind == config::kExternalKind) {
      throw std::invalid_argument("diagnoser '" + name +
                                  "' is external: fdisim has no code for it (docs/PROTOCOL.md)");
    }
    auto diagnoser = std::make_unique<components::DiagnoserComponent>(
        d->name, d->rate_divider, s.dt_ns, config::make_diagnoser(s, *d, context.trim),
        excites(*d));
    // The scenario and the spec outlive the component (both belong to the run).
    diagnoser->set_factory(
        [&s, d, trim = context.trim] { return config::make_diagnoser(s, *d, trim); });
    return diagnoser;
  }
  if (name == "sensors") {
    return std::make_unique<components::SensorsComponent>(setup::sensor_params(s),
                                                          s.sensors.rate_divider);
  }
  if (name == "mrac") return make_mrac(s, context.trim);
  if (name == "autopilot") return make_autopilot(s, context);
  return make_recorder(s, context);
}

std::vector<DiagnoserNames> diagnoser_names(const config::Scenario& s,
                                            const model::TrimPoint& trim) {
  std::vector<DiagnoserNames> all;
  for (const config::DiagnoserSpec& d : s.diagnosers) {
    diagnosis::DiagnoserNames n = config::diagnoser_names(s, d, trim);
    all.push_back({d.name, d.kind, std::move(n.targets), std::move(n.signals)});
  }
  return all;
}

std::vector<int> mrac_surfaces(const config::Scenario& s) {
  std::vector<int> group;
  if (!s.mrac.enabled) return group;
  for (std::size_t i = 0; i < s.aircraft.surfaces.size(); ++i) {
    if (s.aircraft.surfaces[i].group == s.mrac.group) group.push_back(static_cast<int>(i));
  }
  if (group.empty()) {
    throw std::invalid_argument("scenario '" + s.name +
                                "': components.mrac.group: no surface of group '" + s.mrac.group +
                                "'");
  }
  return group;
}

std::vector<record::ScoredFault> scored_faults(const config::Scenario& s) {
  std::vector<record::ScoredFault> faults;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const config::FaultSpec& f = s.faults[i];
    faults.push_back({static_cast<int>(i), f.is_sensor_fault() ? f.sensor : f.surface,
                      f.kind_name(), f.start_ns, f.end_ns});
  }
  return faults;
}

}  // namespace fdisim::assembly
