#pragma once
// Vocabulary types shared by every layer. Kept tiny: every file includes this.
#include <Eigen/Core>

namespace optbench {

using Vector = Eigen::VectorXd;
// A population stores one candidate per COLUMN (Eigen is column-major, so each
// candidate is contiguous in memory and `pop.col(i)` is cheap to pass around).
using Population = Eigen::MatrixXd;
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

// Axis-aligned box [lower, upper]; both vectors have the problem's dimension.
struct Bounds {
  Vector lower;
  Vector upper;
  [[nodiscard]] Eigen::Index dimension() const { return lower.size(); }
  [[nodiscard]] bool contains(const VectorRef& x) const {
    return ((x.array() >= lower.array()) && (x.array() <= upper.array())).all();
  }
};

}  // namespace optbench
