// SPDX-License-Identifier: MIT
// Kind `smac_fdi`: the single-model active FDI of Ducard (2015), diagnosis/smac_fdi/. Its
// params are the table and presets of diagnosis/smac_fdi/smac_fdi_config.h (`fdisim describe
// smac_fdi`).
#include "config/diagnosers/smac_fdi_kind.h"

#include <stdexcept>
#include <string>

#include "config/config_error.h"
#include "config/field_visitors.h"
#include "diagnosis/smac_fdi/smac_fdi_config.h"
#include "diagnosis/smac_fdi/smac_fdi_diagnoser.h"
#include "numerics/units.h"

namespace fdisim::config {
namespace {

namespace sf = diagnosis::smac_fdi;
using fdisim::numerics::kPi;

// The scheme's Params from the kind's params (finish() called): what make and names share.
sf::SmacFdi::Params smac_fdi_params(MapReader& params, const DiagnoserContext& context) {
  const sf::SmacFdiConfig config = read_preset_fields(params, sf::smac_fdi_presets());
  params.finish();
  try {
    return sf::smac_fdi_params(context.aircraft(), config,
                               static_cast<double>(context.dt_ns()) * 1e-9);
  } catch (const std::invalid_argument& e) {
    params.fail(e.what());  // e.g. a surface group SMAC-FDI does not know
  }
}

std::unique_ptr<diagnosis::Diagnoser> make_smac_fdi(MapReader& params,
                                                    const DiagnoserContext& context) {
  sf::SmacFdi::Params p = smac_fdi_params(params, context);
  model::SurfaceVector initial =
      model::SurfaceVector::Zero(static_cast<int>(context.aircraft().surfaces.size()));
  if (context.trim != nullptr) initial = context.trim->deflection_rad;
  try {
    // Built at validation time too, so that inconsistent values fail when the file is loaded.
    auto d = std::make_unique<sf::SmacFdiDiagnoser>(std::move(p), initial);
    if (context.trim == nullptr) return nullptr;
    return d;
  } catch (const std::invalid_argument& e) {
    params.fail(e.what());
  }
}

}  // namespace

DiagnoserKind smac_fdi_kind() {
  DiagnoserKind k;
  k.kind = "smac_fdi";
  k.description = "SMAC-FDI (Ducard 2015): single-model EKF residuals, active actuator isolation";
  k.excites = true;
  k.make = make_smac_fdi;
  k.names = [](MapReader& params, const DiagnoserContext& context) {
    return sf::SmacFdiDiagnoser::names(smac_fdi_params(params, context));
  };
  k.params = table_params(sf::smac_fdi_presets());
  // Figs. 7-10: Gamma2 with its threshold (the fault flag and the isolator's verdict against
  // the truth are the framework's panels), the Lambda_i with their thresholds, the residuals
  // and the excitation. The five control signals are in surfaces.png.
  k.plots = {
      {"Gamma2 [rad/s]", {"gamma2_radps", "gamma2_threshold_radps"}, 1.0},
      {"Lambda ailerons [deg]",
       {"lambda_aileron1_rad", "lambda_aileron2_rad", "lambda_threshold_aileron1_rad"},
       180.0 / kPi},
      {"Lambda elevators [deg]",
       {"lambda_elevator1_rad", "lambda_elevator2_rad", "lambda_threshold_elevator1_rad"},
       180.0 / kPi},
      {"Lambda rudder [deg]", {"lambda_rudder_rad", "lambda_threshold_rudder_rad"}, 180.0 / kPi},
      {"LP1 residuals [rad/s]",
       {"lp1_residual_p_radps", "lp1_residual_q_radps", "lp1_residual_r_radps"},
       1.0},
      {"excitation [deg]", {"excitation_rad"}, 180.0 / kPi},
      // health: lock_in only (absent signals are skipped): phi^, its sigma, the threshold.
      {"lock-in missing fraction [-]",
       {"lockin_missing_fraction", "lockin_sigma", "lockin_failed_fraction"},
       1.0},
  };
  return k;
}

}  // namespace fdisim::config
