// SPDX-License-Identifier: MIT
#include "app/cli/mrac_design_command.h"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/mrac/balanced_truncation.h"
#include "control/mrac/matching.h"
#include "control/mrac/rupp_pitch_model.h"

namespace fdisim::cli {

namespace {

using namespace control::mrac;

struct DesignOptions {
  std::vector<double> num, den, model, lambda;
  int reduce = 0;
};

void print_vector(const char* name, const Eigen::VectorXd& v) {
  std::printf("  %-8s = [", name);
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf("%s%.6g", i ? ", " : "", v(i));
  std::printf("]\n");
}

void print_design(const MatchingProblem& pb) {
  const MatchingParameters m = solve_matching(pb);
  std::printf("  plant    G(s)   = (%s) / (%s)\n", pb.plant.num.to_string(7).c_str(),
              pb.plant.den.to_string(7).c_str());
  std::printf("  model    Gm(s)  = 1 / (%s)\n", pb.P_m.to_string(7).c_str());
  std::printf("  ASG      Lambda = %s\n", pb.Lambda.to_string(7).c_str());
  std::printf("  n = %d, relative degree n* = %d, k_p = %.7g\n", pb.plant.den.degree(),
              pb.plant.relative_degree(), pb.plant.high_frequency_gain());
  print_vector("theta1*", m.theta1);
  print_vector("theta2*", m.theta2);
  std::printf("  theta0*  = %.6g\n  k*       = %.6g\n  theta4*  = %.6g\n", m.theta0, m.k, m.theta4);
  std::printf("  relative residual of Eq. 2.29: %.2e\n", m.relative_residual);
}

void print_thesis_cases() {
  // Full plant: Eq. 2.63 with equal actuation of the three elevators (B [1 1 1]^T).
  const StateSpace full = rupp_equal_actuation_plant();
  // Reduced plant: balanced truncation of the three-input model (its Gramians are Eq. 2.68),
  // summed over the group like the full one.
  const BalancedTruncation bt = balanced_truncation(rupp_three_elevator_plant(), 2);
  StateSpace reduced = bt.reduced;
  reduced.B = bt.reduced.B.rowwise().sum();
  const TransferFunction reduced_tf = to_transfer_function(reduced);
  const TransferFunction channel1 = to_transfer_function(bt.reduced, 0);

  std::printf(
      "Rupp ch. 2: linear pitch model (Eq. 2.63), three elevators, c_u = 1, 0.9, 1.1,\n"
      "equal actuation (the MRAC sees the sum of the three channels).\n\n");
  std::printf("Balanced truncation of Eq. 2.63 to order 2 (compare Eq. 2.68, 2.69):\n");
  print_vector("HSV", bt.hankel_singular_values);
  std::printf("  G_red,1(s) = (%s) / (%s)\n\n", channel1.num.to_string(7).c_str(),
              channel1.den.to_string(7).c_str());

  std::printf("Case 1: reduced plant, Gm = 1/(s+1), Lambda = s+1 (compare Eq. 2.71)\n");
  print_design(
      {reduced_tf, Polynomial::from_real_roots({-1.0}), Polynomial::from_real_roots({-1.0})});
  std::printf("\nCase 2: reduced plant, Gm = 1/(s+1), Lambda = s+10 (compare Eq. 2.74)\n");
  print_design(
      {reduced_tf, Polynomial::from_real_roots({-1.0}), Polynomial::from_real_roots({-10.0})});
  std::printf("\nCase 3: full plant, Gm = 1/(s+50)^2, Lambda = (s+10)^3 (compare Eq. 2.66)\n");
  print_design({to_transfer_function(full), Polynomial::from_real_roots({-50.0, -50.0}),
                Polynomial::from_real_roots({-10.0, -10.0, -10.0})});
}

Polynomial monic_option(const std::vector<double>& c, const char* name) {
  if (c.empty() || c.front() == 0.0) {
    throw std::invalid_argument(std::string(name) + ": expected descending coefficients with a " +
                                "nonzero leading one");
  }
  return Polynomial::descending(c).monic();
}

void run_design(const DesignOptions& o) {
  const bool any = !o.num.empty() || !o.den.empty() || !o.model.empty() || !o.lambda.empty();
  if (!any) {
    if (o.reduce != 0) throw std::invalid_argument("--reduce: needs --num and --den");
    print_thesis_cases();
    return;
  }
  if (o.num.empty() || o.den.empty() || o.model.empty() || o.lambda.empty()) {
    throw std::invalid_argument("--num, --den, --model and --lambda are needed together");
  }
  const Polynomial den_raw = Polynomial::descending(o.den);
  if (den_raw.degree() < 1) throw std::invalid_argument("--den: expected degree >= 1");
  const double lead = den_raw.leading();
  TransferFunction plant{Polynomial::descending(o.num) * (1.0 / lead), den_raw.monic()};
  if (o.reduce != 0) {
    const BalancedTruncation bt = balanced_truncation(controllable_canonical(plant), o.reduce);
    plant = to_transfer_function(bt.reduced);
    std::printf("Balanced truncation to order %d:\n", o.reduce);
    print_vector("HSV", bt.hankel_singular_values);
  }
  print_design({plant, monic_option(o.model, "--model"), monic_option(o.lambda, "--lambda")});
}

}  // namespace

void add_mrac_design_command(CLI::App& app) {
  auto opts = std::make_shared<DesignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mrac-design",
      "Print the MRAC matching parameters theta1*, theta2*, theta0*, k* (Rupp Eq. 2.29).\n"
      "Without options: the thesis's three cases (Eq. 2.71, 2.74, 2.66) computed from the\n"
      "linear pitch model of Eq. 2.63. With options: any plant G(s) = num/den (the healthy,\n"
      "equally actuated group), reference model Gm(s) = 1/model(s) of degree n* (the plant's\n"
      "relative degree) and Lambda(s) of degree n-1. Polynomials are coefficient lists in\n"
      "descending powers, space or comma separated, e.g.\n"
      "  fdisim mrac-design --num 4.5564 0.697 --den 1 0.1523 0.002546 --model 1 1 --lambda 1 10");
  cmd->add_option("--num", opts->num, "Plant numerator k_p Z_a(s), descending powers")
      ->delimiter(',');
  cmd->add_option("--den", opts->den, "Plant denominator P(s), descending powers")->delimiter(',');
  cmd->add_option("--model", opts->model, "Reference model denominator P_m(s), monic, Hurwitz")
      ->delimiter(',');
  cmd->add_option("--lambda", opts->lambda, "ASG denominator Lambda(s), monic, Hurwitz")
      ->delimiter(',');
  cmd->add_option("--reduce", opts->reduce,
                  "Design on the balanced truncation of num/den to this order (Eq. 2.68-2.69)")
      ->check(CLI::PositiveNumber);
  cmd->callback([opts]() {
    try {
      run_design(*opts);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("mrac-design", e.what());
    }
    throw CLI::Success();
  });
}

}  // namespace fdisim::cli
