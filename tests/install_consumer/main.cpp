// SPDX-License-Identifier: MIT
// One step of SMAC-FDI's residual generator (the EKF of Sec. 3.1) on the paper's aircraft,
// built against the installed fdisim package. Prints the roll-rate residual and estimate of
// a first measurement of 0.1 rad/s at 30 m/s (x(0|-1) = 0: residual 0.1, estimate L 0.1).
//   consumer <path of deploy/aircraft/smac-fdi.yaml>
#include <cstdio>
#include <exception>

#include "config/scenario.h"
#include "diagnosis/smac_fdi/residual_generator.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer AIRCRAFT.yaml\n");
    return 2;
  }
  try {
    namespace smac = fdisim::diagnosis::smac_fdi;
    smac::ResidualGenerator::Params p;
    p.model.aircraft = fdisim::config::load_aircraft(argv[1]);
    smac::ResidualGenerator ekf(p);
    smac::ResidualGenerator::Input in;
    in.gyro_B_radps = Eigen::Vector3d(0.1, 0.0, 0.0);
    in.air = {30.0, 0.05, 0.0};
    in.deflection_cmd_rad.resize(static_cast<int>(p.model.aircraft.surfaces.size()));
    const smac::ResidualGenerator::Output out = ekf.step(in);
    std::printf("residual_p_radps %.17g\n", out.residual_radps.x());
    std::printf("estimate_p_radps %.17g\n", out.estimate_radps.x());  // x(k|k) = L y
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
