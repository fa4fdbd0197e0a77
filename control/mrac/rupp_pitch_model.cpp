// SPDX-License-Identifier: MIT
#include "control/mrac/rupp_pitch_model.h"

namespace fdisim::control::mrac {

RuppPitchModel rupp_pitch_model() {
  RuppPitchModel m;
  // Rupp Eq. 2.63.
  m.A << 0, 1, 0, 0,                             //
      0, -94.5389, 0.0126704, -1.39582,          //
      -9.8096, -0.614761, -0.151431, -0.456487,  //
      -0.0890455, 67.7244, -0.14478, -15.964;
  m.B << 0, 0, 0,                 //
      153.153, 137.838, 168.468,  //
      0, 0, 0,                    //
      0, 0, 0;
  m.C << 1, 0, 0, 0;
  m.efficiencies << 1.0, 0.9, 1.1;  // Rupp Eq. 2.61
  return m;
}

StateSpace rupp_three_elevator_plant() {
  const RuppPitchModel m = rupp_pitch_model();
  StateSpace ss;
  ss.A = m.A;
  ss.B = m.B;
  ss.C = m.C;
  return ss;
}

StateSpace rupp_equal_actuation_plant() {
  const RuppPitchModel m = rupp_pitch_model();
  StateSpace ss;
  ss.A = m.A;
  ss.B = m.B * Eigen::Vector3d::Ones();
  ss.C = m.C;
  ss.D = 0.0;
  return ss;
}

}  // namespace fdisim::control::mrac
