#include "discretise.hpp"

#include "../../control/control.hpp"
#include "../../core/errors.hpp"

namespace optbench::sysid {

DiscreteSystem discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double step,
                          const std::vector<bool>& first_order_hold) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  // State [x; z; dz/dt] with dz/dt constant over the step:
  //   exp([[A B 0]; [0 0 I]; [0 0 0]] h) = [[Phi G0 G2]; [0 I hI]; [0 0 I]],
  // so x(h) = Phi x0 + G0 z0 + G2 (z1 - z0)/h.
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  augmented.topLeftCorner(n, n) = a * step;
  augmented.block(0, n, n, m) = b * step;
  augmented.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m) * step;
  // The control library's exponential (scaling and squaring, Higham 2005),
  // compiled there once.
  const Eigen::MatrixXd e = control::expm(augmented);
  if (!e.allFinite()) throw NumericalError("discretise: matrix exponential is not finite");
  DiscreteSystem d;
  d.phi = e.topLeftCorner(n, n);
  d.gamma0 = e.block(0, n, n, m);
  d.gamma1 = e.block(0, n + m, n, m) / step;
  for (Eigen::Index j = 0; j < m; ++j)
    if (!first_order_hold[static_cast<std::size_t>(j)]) d.gamma1.col(j).setZero();
  return d;
}

}  // namespace optbench::sysid
