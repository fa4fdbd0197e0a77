// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>

#include "diagnosis/smac_fdi/smac_fdi.h"
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "tests/support/smac_aircraft.h"

using namespace fdisim;
using namespace fdisim::diagnosis::smac_fdi;

SCENARIO("SmacFdi names every signal it reports") {
  SmacFdi fdi(smac_fdi_params(testing::smac_aircraft()));
  SmacFdi::Input in;
  in.air = {30.0, 0.08, 0.0};
  in.command_rad = model::SurfaceVector::Zero(5);
  const auto out = fdi.step(in);
  const auto names = fdi.signal_names();
  CHECK(names.size() == fdi.signal_values(out).size());
  CHECK(std::find(names.begin(), names.end(), "lambda_rudder_rad") != names.end());
  CHECK(std::find(names.begin(), names.end(), "gamma2_radps") != names.end());
}

SCENARIO("SmacFdi sets its own rate on every block and checks the surface count") {
  SmacFdi::Params p = smac_fdi_params(testing::smac_aircraft());
  p.dt_s = 0.01;
  SmacFdi fdi(p);
  CHECK(fdi.params().residual.dt_s == 0.01);
  CHECK(fdi.params().isolator.dt_s == 0.01);
  p.isolator.surfaces.pop_back();
  CHECK_THROWS_WITH(SmacFdi(p), Catch::Contains("isolator.surfaces"));
}

SCENARIO("SmacFdi on a constant roll-moment discrepancy detects, excites and isolates") {
  // Open loop: the measured roll rate stays 0 while the commands ask for a roll (a surface that
  // does not move); the commands do not answer the excitation, as for a failed surface.
  SmacFdi fdi(smac_fdi_params(testing::smac_aircraft()));
  SmacFdi::Input in;
  in.air = {30.0, 0.0, 0.0};
  in.command_rad = model::SurfaceVector::Zero(5);
  in.command_rad[0] = -0.02;  // aileron1 asks for roll; nothing happens
  in.command_rad[1] = 0.02;
  bool detected = false, excited = false;
  int isolated = -1;
  for (int k = 0; k < 50 * 20; ++k) {
    const auto o = fdi.step(in);
    // Hold the other axes steady: measure what the model predicts for q and r.
    in.gyro_B_radps = Eigen::Vector3d(0.0, fdi.residual_generator().state().x_pred.y(),
                                      fdi.residual_generator().state().x_pred.z());
    detected = detected || o.fault_detected;
    excited = excited || (o.surface_under_test >= 0 && o.excitation_rad.cwiseAbs().maxCoeff() > 0);
    if (o.isolated_surface >= 0 && isolated < 0) isolated = o.isolated_surface;
  }
  CHECK(detected);
  CHECK(excited);
  CHECK(isolated == 0);  // the first aileron tested does not answer
}
