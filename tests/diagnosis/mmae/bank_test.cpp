// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "diagnosis/mmae/measurement_noise.h"
#include "thesis_setup.h"

using namespace fdisim::diagnosis;
using namespace fdisim::diagnosis::testing;
using fdisim::numerics::LinearModel;

TEST_CASE("MMAE bank: hypotheses, signals and initial probabilities of Eq. 3.39") {
  Mmae bank(thesis_mmae_params());
  const std::vector<std::string> expected{"no_failure",   "aileron_1_rad", "aileron_2_rad",
                                          "rudder_1_rad", "rudder_2_rad",  "p_1_radps",
                                          "p_2_radps",    "r_1_radps",     "r_2_radps"};
  CHECK(bank.hypothesis_names() == expected);
  const LinearModel m = rupp_a8_model();
  const Mmae::Output out = bank.step({m.u_op, m.y_op});
  REQUIRE(out.valid);
  CHECK(out.probabilities.sum() == Approx(1.0));
  CHECK(out.x_hat.isApprox(m.x_op));  // trim in, trim out
  CHECK(static_cast<Eigen::Index>(bank.signal_names().size()) == bank.signals(out).size());
  CHECK(bank.signal_names().front() == "p:no_failure");
}

TEST_CASE("MMAE bank: bad input is reported, not thrown, and changes nothing") {
  Mmae bank(thesis_mmae_params());
  const LinearModel m = rupp_a8_model();
  bank.step({m.u_op, m.y_op});
  const Eigen::VectorXd before = bank.filter(0)->x_predicted();
  Eigen::VectorXd y = m.y_op;
  y(2) = std::nan("");
  CHECK_FALSE(bank.step({m.u_op, y}).valid);
  CHECK_FALSE(bank.step({Eigen::VectorXd::Zero(3), m.y_op}).valid);
  CHECK(bank.filter(0)->x_predicted() == before);
}

TEST_CASE("MMAE and EMMAE refuse bad parameters, naming the field") {
  Mmae::Params p = thesis_mmae_params();
  p.monitored_sensors.push_back(8);
  CHECK_THROWS_WITH(Mmae(p), Catch::Contains("monitored_sensors"));
  p = thesis_mmae_params();
  p.rr = 0.0;
  CHECK_THROWS_WITH(Mmae(p), Catch::Contains("rr"));
  p = thesis_mmae_params();
  p.monitored_actuators = {0, 0};
  CHECK_THROWS_WITH(Mmae(p), Catch::Contains("monitored_actuators"));
  Emmae::Params e = thesis_emmae_params();
  e.actuators[0].Qp = -1.0;
  CHECK_THROWS_WITH(Emmae(e), Catch::Contains("Qp"));
  e = thesis_emmae_params();
  e.sigma30 = 0.0;
  CHECK_THROWS_WITH(Emmae(e), Catch::Contains("sigma30"));
  e = thesis_emmae_params();
  e.rr_diag = Eigen::VectorXd::Ones(3);  // 8 outputs
  CHECK_THROWS_WITH(Emmae(e), Catch::Contains("rr_diag"));
  e.rr_diag = Eigen::VectorXd::Zero(8);
  CHECK_THROWS_WITH(Emmae(e), Catch::Contains("rr_diag"));
  p = thesis_mmae_params();
  p.rr_diag = Eigen::VectorXd::Ones(7);
  CHECK_THROWS_WITH(Mmae(p), Catch::Contains("rr_diag"));
}

TEST_CASE("R_r per output: the filters' measurement noise is diag(rr_diag)") {
  CHECK(measurement_noise(2.0, Eigen::VectorXd(), 3) == 2.0 * Eigen::MatrixXd::Identity(3, 3));
  const Eigen::Vector3d d(0.04, 1.0, 3.5);
  CHECK(measurement_noise(1.0, d, 3) == Eigen::MatrixXd(d.asDiagonal()));
  Emmae::Params e = thesis_emmae_params();
  e.rr_diag = Eigen::VectorXd::Constant(8, 0.04);
  const Emmae bank(e);
  CHECK(bank.no_failure_filter().params().Rr == 0.04 * Eigen::MatrixXd::Identity(8, 8));
  CHECK(bank.ekf(1).params().Rr == 0.04 * Eigen::MatrixXd::Identity(8, 8));
}

TEST_CASE("Healthy flight: no false alarm, and the weighted estimate tracks the roll rate") {
  Mmae mmae(thesis_mmae_params());
  Emmae emmae(thesis_emmae_params());
  const LinearModel m = rupp_a8_model();
  LinearTruth truth(m, 21);
  const auto command = sine_inputs(0.0873, 1.0, true);
  double sq_err = 0.0;
  int n = 0;
  for (int k = 0; k < 1200; ++k) {  // 6 s
    const Eigen::VectorXd y = truth.measure_deviation();
    const Eigen::VectorXd cmd = command(k * 0.005);
    const Eigen::VectorXd u = truth.actuate(cmd);
    const Mmae::Output a = mmae.step({m.u_op + cmd, m.y_op + y});
    const Emmae::Output b = emmae.step({m.u_op + cmd, m.y_op + y});
    REQUIRE_FALSE(a.fault_detected);
    REQUIRE_FALSE(b.fault_detected);
    if (k > 200) {
      sq_err += std::pow(a.x_hat(0) - truth.x()(0), 2);
      ++n;
    }
    truth.advance(u, 0.005);
  }
  // Roll rate amplitude about 0.09 rad/s, sensor noise 0.02 rad/s.
  CHECK(std::sqrt(sq_err / n) < 0.01);
  CHECK(emmae.hypothesis_names().size() == 9);
  // p per hypothesis, param per failure hypothesis (none for no failure), x_hat, 2 flags,
  // nis per hypothesis.
  CHECK(emmae.signal_names().size() == 9 + 8 + 8 + 2 + 9);
  CHECK(emmae.signal_names()[9] == "param:" + emmae.hypothesis_names()[1]);
  const Eigen::VectorXd s = emmae.signals(emmae.step({m.u_op, m.y_op}));
  CHECK(static_cast<std::size_t>(s.size()) == emmae.signal_names().size());
  CHECK(s.allFinite());
}
