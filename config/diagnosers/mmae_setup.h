// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "config/diagnoser_kinds.h"
#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/mmae_diagnoser.h"
#include "diagnosis/mmae/model_variants.h"
#include "numerics/linear_model.h"

// What the mmae and emmae kinds share: the monitored components, the bank's outputs, the
// linear model (the scenario's aircraft linearised at its trim) and the observation map.
namespace fdisim::config::mmae_setup {

struct Selection {
  std::vector<std::string> actuators;  ///< monitored surface names
  std::vector<std::string> sensors;    ///< monitored sensor names
  std::vector<std::string> outputs;    ///< the bank's y, sensor names (monitored ones included)
  std::string model = "linearized";
  /// R_r from the sensors' noise (diag sigma_i^2 / T_y,i^2) instead of rr I (Rupp Eq. 3.38).
  bool rr_from_sensors = false;
  /// The surfaces' actuator lags (aircraft time_constant_s) in the bank's model
  /// (diagnosis::with_input_lag); false: none, as in Rupp.
  bool actuator_lag = false;
  diagnosis::DeclarationParams declaration;
};

/// Reads actuators, sensors, outputs, model and the declaration keys (not finish()).
Selection read_selection(MapReader& params, const DiagnoserContext& context);

/// The noise and probability parameters MMAE and EMMAE share (Rupp Eqs. 3.38-3.39, 4.61):
/// rv, rr, p_floor, p_initial_failure, read into either bank's Params.
template <class BankParams>
void read_shared_params(MapReader& params, BankParams& p) {
  p.rv = params.optional<double>("rv", p.rv, positive());
  p.rr = params.optional<double>("rr", p.rr, positive());
  p.p_floor = params.optional<double>("p_floor", p.p_floor, Bounds{0.0, 0.1, false, false});
  p.p_initial_failure = params.optional<double>("p_initial_failure", p.p_initial_failure,
                                                Bounds{0.0, 0.1, true, false});
}

struct Bank {
  numerics::LinearModel model;  ///< inputs: every surface then throttle; outputs: Selection
  diagnosis::Normalization normalization;
  diagnosis::MmaeObservationMap map;
  std::vector<int> actuator_inputs;  ///< model input index per monitored actuator
  std::vector<int> sensor_outputs;   ///< model output index per monitored sensor
  std::vector<std::string> targets;  ///< actuators then sensors
};

/// `model: linearized`: the scenario's aircraft linearised at the trim with model::linearize
/// (states u v w p q r phi theta), normalised with the scales of Rupp App. A.9 carried over to
/// these coordinates. `model: thesis`: build_thesis_bank.
Bank build_bank(const Selection& selection, const DiagnoserContext& context);

/// Where Rupp's A.8 inputs and outputs are in a scenario (`model: thesis`): inputs aileron 1,
/// aileron 2, elevator, rudder 1, rudder 2 (the groups' surfaces in aircraft order), thrust;
/// outputs p, the first redundant p sensor, q, r, the first redundant r sensor, u, v, w (from
/// the air data). `error` is non-empty when the scenario lacks the set-up.
struct ThesisLayout {
  std::vector<int> input_surface;  ///< surface index per model input, -1 = thrust
  std::vector<std::string> input_names, output_names;
  std::vector<int> output_code;  ///< MmaeObservationMap::output_channel
  std::string error;
};
ThesisLayout thesis_layout(const Scenario& s);

/// The filters of Rupp's experiments: the A.8 matrices normalised by A.9, about the scenario's
/// trim, on the nonlinear plant (diagnosis/mmae/README.md, "model: thesis"): model,
/// normalisation, inputs and outputs of the map; build_bank adds the rest.
Bank build_thesis_bank(const DiagnoserContext& context);

/// `rr_from_sensors`: the normalised variance of each bank output's noise, from the scenario's
/// sensor sigmas (a redundant sensor's own sigma if set; u, v, w of model thesis from the air
/// data at the trim airspeed: sigma_V, V0 sigma_beta, V0 sigma_alpha).
Eigen::VectorXd sensor_noise_rr(const Bank& bank, const DiagnoserContext& context);

/// Panels of the hypothesis probabilities (actuators, sensors) for the usual names (surfaces
/// of the Rupp set-up and the channels; `fdisim plot` skips the columns a run does not have).
std::vector<DiagnoserPlot> probability_plots();
/// EMMAE's parameter estimates: stuck positions [deg], failed sensor outputs [deg/s or SI].
std::vector<DiagnoserPlot> parameter_plots();

}  // namespace fdisim::config::mmae_setup
