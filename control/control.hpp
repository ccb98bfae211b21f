#pragma once
// A small control toolkit on Eigen for small dense systems: continuous
// algebraic Riccati equation, LQR / LQI design, the dual Kalman gain, exact
// zero-order-hold discretisation, eigenvalue stability checks and singular
// values of a transfer matrix over a frequency grid. Methods and sources are
// in README.md and at each definition (control.cpp, kernels.hpp).
#include <complex>
#include <string>

#include <Eigen/Core>

#include "../core/errors.hpp"

namespace optbench::control {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

// Why a Riccati solve failed.
enum class RiccatiFailure {
  weight_not_positive_definite,  // R (or the noise covariance) is not SPD
  singular_iterate,              // Hamiltonian eigenvalue on the imaginary axis
  not_converged,                 // sign iteration did not settle (eigenvalues near the axis)
  ill_conditioned_subspace,      // stable subspace not of the form [I; P]
  non_finite,                    // overflow
  not_stabilising,               // A - B K has an eigenvalue with real part >= 0
  inaccurate                     // relative residual above the accepted level after refinement
};
std::string to_string(RiccatiFailure failure);

// Thrown when a Riccati equation has no (trustworthy) stabilising solution.
class RiccatiError : public NumericalError {
 public:
  RiccatiError(RiccatiFailure failure, const std::string& what)
      : NumericalError(what), failure_(failure) {}
  [[nodiscard]] RiccatiFailure failure() const { return failure_; }

 private:
  RiccatiFailure failure_;
};

struct CareSolution {
  Matrix P;                           // stabilising solution, symmetric
  double relative_residual = 0.0;     // ||A'P+PA-PGP+Q||_F / (2||A'P||_F+||PGP||_F+||Q||_F)
  double closed_loop_max_real = 0.0;  // max Re eig(A - G P) < 0
  int sign_iterations = 0;
  int refinement_steps = 0;  // Newton-Kleinman steps taken after the sign function
};

// Relative residual level above which a Newton-Kleinman step is taken, and
// the level a solution must reach to be accepted at all.
inline constexpr double care_refine_above = 1e-13;
inline constexpr double care_accept_below = 1e-8;

// A'P + PA - P B R^-1 B' P + Q = 0 for the stabilising P (A n x n, B n x m,
// Q n x n symmetric PSD, R m x m SPD). Matrix sign function with determinant
// scaling, then Newton-Kleinman refinement while the residual is above
// care_refine_above. Throws RiccatiError (a NumericalError) on failure.
CareSolution solve_care(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r);

// The same relative residual as CareSolution::relative_residual, for any P.
double care_relative_residual(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r,
                              const Matrix& p);

// A'X + XA + W = 0 (Bartels & Stewart 1972 on the real Schur form).
// Throws NumericalError if A and -A' share an eigenvalue (singular equation).
Matrix solve_lyapunov(const Matrix& a, const Matrix& w);

struct Regulator {
  Matrix K;  // u = -K x
  CareSolution riccati;
};

// Linear-quadratic regulator: minimises integral x'Qx + u'Ru for xdot = Ax + Bu.
Regulator lqr(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r);

// LQI augmentation: states [x; x_i] with x_i' = C x - reference, so
// A_aug = [A 0; C 0], B_aug = [B; 0] (the sign of problems/helicopter/DEFINITION.md section 2).
struct Augmented {
  Matrix A;
  Matrix B;
};
Augmented lqi_augment(const Matrix& a, const Matrix& b, const Matrix& c);
// LQR on the augmented system; K = [K_x K_i] (columns n, then p).
Regulator lqi(const Matrix& a, const Matrix& b, const Matrix& c, const Matrix& q_augmented,
              const Matrix& r);

// Steady-state Kalman filter gain L = P C' Rn^-1, with
// A P + P A' - P C' Rn^-1 C P + G Qn G' = 0 (the dual Riccati equation).
struct Estimator {
  Matrix L;
  CareSolution riccati;  // P is the error covariance
};
Estimator kalman_gain(const Matrix& a, const Matrix& c, const Matrix& g, const Matrix& q_noise,
                      const Matrix& r_noise);

// exp(A), scaling and squaring with Pade approximants (Higham 2005).
Matrix expm(const Matrix& a);

// Exact zero-order-hold discretisation: x[k+1] = Phi x[k] + Gamma u[k], from
// exp([A B; 0 0] dt) = [Phi Gamma; 0 I] (Van Loan 1978, IEEE TAC 23:395-404).
struct DiscreteSystem {
  Matrix Phi;
  Matrix Gamma;
};
DiscreteSystem c2d_zoh(const Matrix& a, const Matrix& b, double dt);

Eigen::VectorXcd eigenvalues(const Matrix& a);
double max_real_eigenvalue(const Matrix& a);
// True when every eigenvalue has real part < -margin.
bool is_hurwitz(const Matrix& a, double margin = 0.0);

// State-space model xdot = Ax + Bu, y = Cx + Du.
struct StateSpace {
  Matrix A, B, C, D;
};
// G(j w) = C (j w I - A)^-1 B + D.
Eigen::MatrixXcd frequency_response(const StateSpace& system, double omega);
// Singular values of G(j w), descending, one column per omega.
Matrix singular_values(const StateSpace& system, const Vector& omegas);
// Series connection: first `first`, then `second` (y = second(first(u))).
StateSpace series(const StateSpace& first, const StateSpace& second);
// n points logarithmically spaced from 10^lo to 10^hi.
Vector logspace(double lo, double hi, int n);

}  // namespace optbench::control
