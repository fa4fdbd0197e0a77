// SPDX-License-Identifier: MIT
// `model: thesis` of the mmae and emmae kinds: the filters of Rupp's experiments (matrices of
// App. A.8, normalisation A.9) running on the simulator's nonlinear aircraft, as the thesis
// ran them on its nonlinear model (Sec. 3.5: "tested on the nonlinear model ... For the
// design of the Kalman filters the nonlinear model needs to be linearized").
#include <string>

#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/rupp_model.h"
#include "model/rigid_body_state.h"

namespace fdisim::config::mmae_setup {

namespace {

namespace rupp = diagnosis::rupp;

// Surfaces of a group in aircraft order (clones included).
std::vector<int> group_surfaces(const Scenario& s, const std::string& group) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.aircraft.surfaces.size(); ++i) {
    if (s.aircraft.surfaces[i].group == group) out.push_back(static_cast<int>(i));
  }
  return out;
}

// Index into sensors.extra of the first redundant sensor on `channel`, -1 if none.
int first_extra_on(const Scenario& s, const std::string& channel) {
  for (std::size_t i = 0; i < s.sensors.extra.size(); ++i) {
    if (s.sensors.extra[i].channel == channel) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

ThesisLayout thesis_layout(const Scenario& s) {
  ThesisLayout layout;
  const std::vector<int> ailerons = group_surfaces(s, "aileron");
  const std::vector<int> elevators = group_surfaces(s, "elevator");
  const std::vector<int> rudders = group_surfaces(s, "rudder");
  const int p2 = first_extra_on(s, "p");
  const int r2 = first_extra_on(s, "r");
  if (ailerons.size() != 2 || elevators.empty() || rudders.size() != 2 || p2 < 0 || r2 < 0) {
    layout.error =
        "model 'thesis' needs Rupp's Sec. 3.5 set-up: two surfaces in group aileron, one in "
        "elevator, two in rudder (found " +
        std::to_string(ailerons.size()) + ", " + std::to_string(elevators.size()) + ", " +
        std::to_string(rudders.size()) +
        ") and a redundant sensor on channel p and one on r (components.sensors.extra)";
    return layout;
  }
  if (s.trim.heading_rad != 0.0) {
    layout.error =
        "model 'thesis' needs initial.trim.heading_deg 0 (Rupp's A.8 is linearised "
        "at the quaternion q0 = 1, q3 = 0)";
    return layout;
  }
  // Rupp Eq. 3.34: aileron 1, aileron 2, elevator, rudder 1, rudder 2, thrust.
  layout.input_surface = {ailerons[0], ailerons[1], elevators[0], rudders[0], rudders[1], -1};
  for (int i : layout.input_surface) {
    layout.input_names.push_back(i < 0 ? "thrust"
                                       : s.aircraft.surfaces[static_cast<std::size_t>(i)].name);
  }
  // Rupp Eq. 3.35 (rebuilt): p1, p2, q, r1, r2, u, v, w.
  const std::string p2_name = s.sensors.extra[static_cast<std::size_t>(p2)].name;
  const std::string r2_name = s.sensors.extra[static_cast<std::size_t>(r2)].name;
  layout.output_names = {"p", p2_name, "q", "r", r2_name, "u", "v", "w"};
  using Map = diagnosis::MmaeObservationMap;
  layout.output_code = {3,
                        Map::kRedundant + p2,
                        4,
                        5,
                        Map::kRedundant + r2,
                        Map::kBodyVelocity + 0,
                        Map::kBodyVelocity + 1,
                        Map::kBodyVelocity + 2};
  return layout;
}

Bank build_thesis_bank(const DiagnoserContext& context) {
  const Scenario& s = context.scenario;
  const model::TrimPoint& trim = *context.trim;
  const ThesisLayout layout = thesis_layout(s);  // checked by read_selection

  Bank bank;
  numerics::LinearModel& m = bank.model;
  m = diagnosis::rupp_a8_model();  // Rupp App. A.8 (A, B, C as printed, rebuilt)
  m.input_names = layout.input_names;
  m.output_names = layout.output_names;
  // The operating point is the simulator's trim, not Eq. 3.33-3.34 as printed: that set
  // point (surfaces 0, thrust 50 N) is not an exact equilibrium of the thesis's own model
  // (C_M = -0.1 alpha != 0 at alpha = 0.028 rad needs about 1 deg of elevator; the drag at
  // 38.4 m/s is about 58 N). Deviations about a point that is not an equilibrium would be a
  // constant bias on every filter. The simulator's trim of rupp.yaml at 38.4 m/s has u and w
  // within 0.1 % and 2 % of Rupp's 38.3988 / 1.08312 m/s (test_mmae_thesis_model).
  const Eigen::Quaterniond& q = trim.state.q_NB;
  const Eigen::Vector3d& v = trim.state.velocity_B_mps;
  m.x_op.resize(8);
  // States p q r q1 q2 u v w; q1 = x, q2 = y of q_NB (q0 = w; A.8 is linearised at q0 = 1,
  // q3 = 0, i.e. heading 0).
  m.x_op << trim.state.omega_B_radps(0), trim.state.omega_B_radps(1), trim.state.omega_B_radps(2),
      q.x(), q.y(), v.x(), v.y(), v.z();
  const double max_thrust_N = context.aircraft().thrust.max_thrust_N;
  m.u_op.resize(6);
  for (int j = 0; j < 5; ++j) {
    m.u_op(j) = trim.deflection_rad[layout.input_surface[static_cast<std::size_t>(j)]];
  }
  m.u_op(rupp::kThrust) = max_thrust_N * trim.throttle;  // Rupp's f [N] = T of the plant
  m.y_op = m.C * m.x_op;
  m.D = Eigen::MatrixXd::Zero(m.outputs(), m.inputs());
  bank.normalization = diagnosis::rupp_a9_normalization();  // Rupp App. A.9

  bank.map.input_surface = layout.input_surface;
  bank.map.output_channel = layout.output_code;
  bank.map.throttle_gain = max_thrust_N;
  return bank;
}

}  // namespace fdisim::config::mmae_setup
