// SPDX-License-Identifier: MIT
#include "numerics/dare.h"

#include <sstream>
#include <stdexcept>

#include <Eigen/LU>

namespace fdisim::numerics {
namespace {

void check_sizes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R) {
  const auto n = A.rows();
  std::ostringstream msg;
  if (A.cols() != n)
    msg << "A must be square, found " << A.rows() << "x" << A.cols();
  else if (B.rows() != n)
    msg << "B must have " << n << " rows, found " << B.rows();
  else if (Q.rows() != n || Q.cols() != n)
    msg << "Q must be " << n << "x" << n;
  else if (R.rows() != B.cols() || R.cols() != B.cols())
    msg << "R must be " << B.cols() << "x" << B.cols();
  if (!msg.str().empty()) throw std::invalid_argument("solve_dare: " + msg.str());
}

}  // namespace

DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, int max_iterations,
                        double tolerance) {
  check_sizes(A, B, Q, R);
  const Eigen::FullPivLU<Eigen::MatrixXd> R_lu(R);
  if (!R_lu.isInvertible()) throw std::invalid_argument("solve_dare: R must be invertible");
  const auto n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);

  Eigen::MatrixXd Ak = A;
  // Symmetrised from a separate matrix: in place, (Gk + Gk') would read entries it has already
  // overwritten (Eigen evaluates it without a temporary) and leave Gk unsymmetric.
  const Eigen::MatrixXd BRB = B * R_lu.solve(B.transpose());
  Eigen::MatrixXd Gk = 0.5 * (BRB + BRB.transpose());
  Eigen::MatrixXd Hk = 0.5 * (Q + Q.transpose());

  DareSolution out;
  for (int k = 0; k < max_iterations; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd W_A = W.solve(Ak);  // W^-1 A_k
    const Eigen::MatrixXd W_G = W.solve(Gk);  // W^-1 G_k
    const Eigen::MatrixXd H_next = Hk + Ak.transpose() * Hk * W_A;
    const Eigen::MatrixXd G_next = Gk + Ak * W_G * Ak.transpose();
    Ak = Ak * W_A;
    const double change = (H_next - Hk).cwiseAbs().maxCoeff();
    const double size = H_next.cwiseAbs().maxCoeff();
    // Symmetrise: round-off would otherwise break the symmetry the algorithm preserves.
    Hk = 0.5 * (H_next + H_next.transpose());
    Gk = 0.5 * (G_next + G_next.transpose());
    out.iterations = k + 1;
    if (change <= tolerance * (1.0 + size)) {
      out.converged = true;
      break;
    }
  }
  out.X = Hk;
  out.residual = dare_residual(A, B, Q, R, Hk);
  return out;
}

double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd BtXA = B.transpose() * X * A;
  const Eigen::MatrixXd S = R + B.transpose() * X * B;
  const Eigen::MatrixXd res =
      A.transpose() * X * A - X - BtXA.transpose() * S.partialPivLu().solve(BtXA) + Q;
  return res.cwiseAbs().maxCoeff();
}

}  // namespace fdisim::numerics
