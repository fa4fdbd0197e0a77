// SPDX-License-Identifier: MIT
#include <cmath>

#include <catch2/catch.hpp>

#include "diagnosis/mmae/failure_ekf.h"
#include "diagnosis/mmae/rupp_model.h"
#include "numerics/discretize.h"
#include "numerics/random.h"

using namespace fdisim::diagnosis;
using fdisim::numerics::DiscreteModel;

namespace {

DiscreteModel rupp_discrete() {
  return fdisim::numerics::euler_discretize(normalized(rupp_a8_model(), rupp_a9_normalization()),
                                            0.005);
}

Eigen::VectorXd random_vector(int n, fdisim::numerics::RandomStream& rng) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.normal();
  return v;
}

template <class Fn>
Eigen::MatrixXd finite_difference(const Fn& fn, const Eigen::VectorXd& at) {
  const double h = 1e-6;
  const Eigen::VectorXd f0 = fn(at);
  Eigen::MatrixXd J(f0.size(), at.size());
  for (Eigen::Index j = 0; j < at.size(); ++j) {
    Eigen::VectorXd plus = at, minus = at;
    plus(j) += h;
    minus(j) -= h;
    J.col(j) = (fn(plus) - fn(minus)) / (2.0 * h);
  }
  return J;
}

}  // namespace

TEST_CASE("EKF Jacobians equal finite differences of f_z and h (Eq. 4.43-4.46, 4.54-4.57)") {
  fdisim::numerics::RandomStream rng(11);
  for (const auto& [kind, index] :
       {std::pair{FailureParameterKind::actuator_position, rupp::kAileron2},
        std::pair{FailureParameterKind::actuator_position, rupp::kRudder1},
        std::pair{FailureParameterKind::sensor_output, rupp::kRollRate1},
        std::pair{FailureParameterKind::sensor_output, rupp::kYawRate2}}) {
    const FailureParameterModel m(rupp_discrete(), kind, index);
    const Eigen::VectorXd z = random_vector(9, rng), u = random_vector(6, rng);
    const auto f_of_z = [&](const Eigen::VectorXd& zz) { return m.f(zz, u); };
    const auto f_of_u = [&](const Eigen::VectorXd& uu) { return m.f(z, uu); };
    const auto h_of_z = [&](const Eigen::VectorXd& zz) { return m.h(zz, u); };
    const auto h_of_u = [&](const Eigen::VectorXd& uu) { return m.h(z, uu); };
    CHECK((finite_difference(f_of_z, z) - m.F_z()).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((finite_difference(f_of_u, u) - m.G_z()).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((finite_difference(h_of_z, z) - m.H_z()).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((finite_difference(h_of_u, u) - m.D_z()).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("Structure of the failure models (Eq. 4.44-4.47, 4.57-4.58)") {
  const DiscreteModel d = rupp_discrete();
  const FailureParameterModel act(d, FailureParameterKind::actuator_position, rupp::kAileron2);
  CHECK(act.F_z().block(0, 8, 8, 1) == d.Gamma.col(rupp::kAileron2));  // M = G_u^(i)
  CHECK(act.G_z().col(rupp::kAileron2).isZero());                      // (0,i) G_u
  CHECK(act.G_z().col(rupp::kAileron1).head(8) == d.Gamma.col(rupp::kAileron1));
  CHECK(act.H_z().col(8).isZero());  // C_theta = 0
  CHECK(act.F_z()(8, 8) == 1.0);
  CHECK(act.Gv().col(rupp::kAileron2).isZero());
  const FailureParameterModel sen(d, FailureParameterKind::sensor_output, rupp::kRollRate1);
  CHECK(sen.H_z().row(rupp::kRollRate1).head(8).isZero());  // (i,0) H
  CHECK(sen.H_z()(rupp::kRollRate1, 8) == 1.0);             // C_theta = e_i
  CHECK(sen.H_z().col(8).sum() == 1.0);
  CHECK(sen.F_z().block(0, 8, 8, 1).isZero());  // M = 0, Eq. 4.55
  CHECK_THROWS_WITH(FailureParameterModel(d, FailureParameterKind::sensor_output, 8),
                    Catch::Contains("index"));
}

TEST_CASE("Pseudo-noise Q_p enters the parameter variance of the data update (Eq. 4.60)") {
  const DiscreteModel d = rupp_discrete();
  FailureEkf::Params p;
  p.Rv = 0.001 * Eigen::MatrixXd::Identity(6, 6);
  p.Rr = Eigen::MatrixXd::Identity(8, 8);
  p.Sigma10 = Eigen::MatrixXd::Identity(8, 8);
  p.Qp = 0.0;
  FailureEkf without(FailureParameterModel(d, FailureParameterKind::actuator_position, 1), p);
  p.Qp = 0.01;
  FailureEkf with(FailureParameterModel(d, FailureParameterKind::actuator_position, 1), p);
  const Eigen::VectorXd y = Eigen::VectorXd::Constant(8, 0.3), u = Eigen::VectorXd::Zero(6);
  without.update(y, u);
  with.update(y, u);
  Eigen::MatrixXd diff = with.Sigma_filtered() - without.Sigma_filtered();
  CHECK(diff(8, 8) == Approx(0.01));
  diff(8, 8) = 0.0;
  CHECK(diff.isZero(0.0));
}

TEST_CASE("The actuator EKF estimates a locked input of a small system") {
  // x+ = 0.9 x + 0.1 (u1 + u2), y = x + r; input 2 locked at 0.3 while u1 = u2 = sin.
  DiscreteModel d;
  d.Phi = Eigen::MatrixXd::Constant(1, 1, 0.9);
  d.Gamma = Eigen::MatrixXd::Constant(1, 2, 0.1);
  d.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  FailureEkf::Params p;
  p.Rv = 0.0001 * Eigen::MatrixXd::Identity(2, 2);
  p.Rr = Eigen::MatrixXd::Constant(1, 1, 0.0004);
  p.Sigma10 = Eigen::MatrixXd::Identity(1, 1);
  p.Qp = 1e-6;
  FailureEkf ekf(FailureParameterModel(d, FailureParameterKind::actuator_position, 1), p);
  fdisim::numerics::RandomStream rng(3);
  double x = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const double cmd = std::sin(0.01 * k);
    Eigen::VectorXd u(2);
    u << cmd, cmd;
    ekf.update(Eigen::VectorXd::Constant(1, x + 0.02 * rng.normal()), u);
    ekf.predict(u);
    x = 0.9 * x + 0.1 * (cmd + 0.3);
  }
  CHECK(ekf.parameter() == Approx(0.3).margin(0.01));
}
