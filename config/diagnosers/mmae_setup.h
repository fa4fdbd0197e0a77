// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "config/diagnoser_kinds.h"
#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/mmae_config.h"
#include "diagnosis/mmae/mmae_diagnoser.h"
#include "diagnosis/mmae/model_variants.h"
#include "fields/field.h"
#include "numerics/linear_model.h"

// What the mmae and emmae kinds share: the monitored components, the bank's outputs, the
// linear model (the scenario's aircraft linearised at its trim) and the observation map.
namespace fdisim::config::mmae_setup {

/// The bank's model (`model:`): the scenario's aircraft linearised at its trim, or Rupp's A.8.
enum class BankModel { linearized, thesis };
inline fields::EnumNames<BankModel> enum_names(BankModel) {
  static constexpr fields::EnumName<BankModel> kNames[] = {{BankModel::linearized, "linearized"},
                                                           {BankModel::thesis, "thesis"}};
  return fields::names_of(kNames);
}

/// The matched banks (docs/schemes/emmae.md, "Matched banks"): the bank's R_r and model made to
/// match the plant the filters run on. Adopted by EMMAE (with the jump rule its goal is met);
/// tried on MMAE and not adopted there (docs/schemes/mmae.md, "Experimental options").
struct MatchedBanks {
  /// R_r from the sensors' noise (diag sigma_i^2 / T_y,i^2) instead of rr I (Rupp Eq. 3.38).
  bool rr_from_sensors = false;
  /// The surfaces' actuator lags (aircraft time_constant_s) in the bank's model
  /// (diagnosis::with_input_lag); false: none, as in Rupp.
  bool actuator_lag = false;
};

/// Turbulence in the banks' model (ours, issue 22; diagnosis/mmae/turbulence_noise.h): the
/// Dryden turbulence the filters are designed for, at the scenario's trim (a design choice,
/// not the truth's wind).
struct Disturbance {
  double design_turbulence_w20_mps = 0.0;  ///< W20 [m/s]; 0: none, as in Rupp
};

template <class V>
void visit_fields(V& v, Disturbance& d) {
  v.field({"design_turbulence_w20_mps", "m/s",
           "W20 of the Dryden turbulence in the filters' model (light 7.7); 0: none",
           fields::in_range(0, 100)},
          d.design_turbulence_w20_mps);
}

struct Selection {
  std::vector<std::string> actuators;  ///< monitored surface names
  std::vector<std::string> sensors;    ///< monitored sensor names
  std::vector<std::string> outputs;    ///< the bank's y, sensor names (monitored ones included)
  BankModel model = BankModel::linearized;
  MatchedBanks matched;  ///< keys of their own (BankKindParams' table)
  Disturbance disturbance;
};

template <class V>
void visit_fields(V& v, Selection& s) {
  v.field({"actuators", "", "monitored surfaces (names of the aircraft's)"}, s.actuators);
  v.field({"sensors", "", "monitored sensors (channels or redundant sensors)"}, s.sensors);
  v.field({"model", "", "linearized: the aircraft at its trim; thesis: Rupp's A.8"}, s.model);
  v.field({"outputs", "", "the bank's outputs; []: air data, gyros, redundant sensors"}, s.outputs);
}

template <class V>
void visit_fields(V& v, MatchedBanks& m) {
  v.field({"rr_from_sensors", "", "R_r from the sensors' noise instead of rr I"},
          m.rr_from_sensors);
  v.field({"actuator_lag", "", "the actuators' lags in the bank's model"}, m.actuator_lag);
}

/// A kind's whole params: the selection, then the bank's keys (and EMMAE's Q_p).
template <class BankParams, class Extra = std::nullptr_t>
struct BankKindParams {
  Selection selection;
  BankParams bank;
  Extra extra{};
};
template <class V, class BankParams, class Extra>
void visit_fields(V& v, BankKindParams<BankParams, Extra>& k) {
  visit_fields(v, k.selection);
  // EMMAE's matched banks are adopted; MMAE's are experimental (MatchedBanks).
  constexpr bool mmae = std::is_same_v<BankParams, diagnosis::Mmae::Params>;
  if constexpr (!mmae) visit_fields(v, k.selection.matched);
  visit_fields(v, k.selection.disturbance);
  diagnosis::visit_fields(v, k.bank);
  if constexpr (!std::is_same_v<Extra, std::nullptr_t>) diagnosis::visit_fields(v, k.extra);
  if constexpr (mmae) {
    v.group(fields::experimental_group("options tried and not adopted; see docs/schemes/mmae.md"),
            k.selection.matched);
  }
}

/// Checks the selection read by the table against the scenario (names, the thesis model's
/// layout) and completes its outputs; errors at the offending key of `params`.
void check_selection(MapReader& params, const DiagnoserContext& context, Selection& selection);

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
/// trim, on the nonlinear plant (docs/schemes/mmae.md, "model: thesis"): model,
/// normalisation, inputs and outputs of the map; build_bank adds the rest.
Bank build_thesis_bank(const DiagnoserContext& context);

/// `rr_from_sensors` (MatchedBanks): the normalised variance of each bank output's noise, from the
/// scenario's sensor sigmas (a redundant sensor's own sigma if set; u, v, w of model thesis from
/// the air data at the trim airspeed: sigma_V, V0 sigma_beta, V0 sigma_alpha).
Eigen::VectorXd sensor_noise_rr(const Bank& bank, const DiagnoserContext& context);

/// Disturbance: the Dryden turbulence of W20 w20_mps at the scenario's trim altitude and
/// airspeed in the bank's model (diagnosis::turbulence_noise).
diagnosis::TurbulenceNoise turbulence_at_trim(const Bank& bank, const DiagnoserContext& context,
                                              double ts_s, double w20_mps);

/// A bank's Params as both kinds make them, with the bank they run on.
template <class BankParams>
struct BuiltBank {
  BankParams params;
  Bank bank;
};

/// Reads a kind's params (finish() called), checks the selection and, given a trim, builds the
/// bank and fills what both banks' Params share (model, normalisation, R_r, step); nullopt while
/// the scenario is only being validated. `kind` is the whole params read (selection and bank).
template <class BankParams, class Extra>
std::optional<BuiltBank<BankParams>> read_bank(
    MapReader& params, const DiagnoserContext& context, BankKindParams<BankParams, Extra>& kind,
    const std::vector<fields::Preset<BankKindParams<BankParams, Extra>>>& presets) {
  kind = read_preset_fields(params, presets);
  params.finish();
  check_selection(params, context, kind.selection);
  if (!context.trim) return std::nullopt;
  BuiltBank<BankParams> b{kind.bank, build_bank(kind.selection, context)};
  b.params.model = b.bank.model;
  b.params.normalization = b.bank.normalization;
  if (kind.selection.matched.rr_from_sensors) b.params.rr_diag = sensor_noise_rr(b.bank, context);
  b.params.ts_s = static_cast<double>(context.dt_ns()) * 1e-9;
  if (kind.selection.disturbance.design_turbulence_w20_mps > 0.0) {
    b.params.turbulence = turbulence_at_trim(b.bank, context, b.params.ts_s,
                                             kind.selection.disturbance.design_turbulence_w20_mps);
  }
  return b;
}

/// The presets of the kinds (the first the default): `robust` (issue 22) and `paper` (Rupp's
/// values and set-up). docs/schemes/mmae.md, docs/schemes/emmae.md.
using MmaeKindParams = BankKindParams<diagnosis::Mmae::Params>;
using EmmaeKindParams = BankKindParams<diagnosis::Emmae::Params, diagnosis::EmmaeQp>;
const std::vector<fields::Preset<MmaeKindParams>>& mmae_presets();
const std::vector<fields::Preset<EmmaeKindParams>>& emmae_presets();

/// Panels of the hypothesis probabilities (actuators, sensors) for the usual names (surfaces
/// of the Rupp set-up and the channels; `fdisim plot` skips the columns a run does not have).
std::vector<DiagnoserPlot> probability_plots();
/// EMMAE's parameter estimates: stuck positions [deg], failed sensor outputs [deg/s or SI].
std::vector<DiagnoserPlot> parameter_plots();

}  // namespace fdisim::config::mmae_setup
