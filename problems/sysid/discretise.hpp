#pragma once
// Exact discretisation of x' = A x + B z over one sampling step h, with each
// input held either constant (zero-order hold: the pilot's commands, which a
// digital flight computer holds between samples) or varying linearly between
// samples (first-order hold: measured states used as inputs of a sub-model,
// which are smooth signals). Franklin, Powell & Workman, "Digital Control of
// Dynamic Systems", 3rd ed., 1998, sections 6.3.1 (ZOH) and 6.3.2 (triangle
// hold / FOH): both via one matrix exponential of an augmented matrix,
// computed by Eigen's scaling-and-squaring Pade method (Higham, SIAM J.
// Matrix Anal. Appl. 26(4), 2005).
#include <vector>

#include <Eigen/Core>

namespace optbench::sysid {

// x_{k+1} = phi x_k + gamma0 z_k + gamma1 (z_{k+1} - z_k); the gamma1 column
// of a ZOH input is zero.
struct DiscreteSystem {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd gamma0;
  Eigen::MatrixXd gamma1;
};

// first_order_hold[j] says whether input j is FOH (else ZOH); its size must
// equal b.cols(). Throws NumericalError if the exponential is not finite.
DiscreteSystem discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double step,
                          const std::vector<bool>& first_order_hold);

}  // namespace optbench::sysid
