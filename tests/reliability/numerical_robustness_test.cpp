// Numerical robustness of the Riccati solver and the helicopter design chain
// (problems/helicopter/DEFINITION.md, sections 2 and 6) inside
// the search box z in [-2, 4] and far beyond it, on ill-conditioned and
// uncontrollable models. Every call must either return a finite, stabilising
// answer or throw a typed error (NumericalError / ConfigError): never NaN,
// never another exception, never a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../control/control.hpp"
#include "../../core/errors.hpp"
#include "../../core/rng.hpp"
#include "../../problems/helicopter/model.hpp"

namespace optbench::reliability {
namespace {

using control::Matrix;
using nlohmann::json;

// Inner-loop design model of DEFINITION.md section 2: x_in = [theta phi q p a_s b_s r
// psi], u_in = [lat lon ped], y_in = [phi theta psi].
struct InnerPlant {
  Matrix A, B, C;
};

InnerPlant inner_plant(const heli::Model& model) {
  const int states[] = {heli::theta, heli::phi, heli::q, heli::p,
                        heli::a_s,   heli::b_s, heli::r, heli::psi};
  const int inputs[] = {heli::lat, heli::lon, heli::ped};
  const auto a = model.a_matrix();
  const auto b = model.b_matrix();
  InnerPlant plant{Matrix(8, 8), Matrix(8, 3), Matrix::Zero(3, 8)};
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) plant.A(i, j) = a(states[i], states[j]);
    for (int j = 0; j < 3; ++j) plant.B(i, j) = b(states[i], inputs[j]);
  }
  plant.C(0, 1) = 1.0;  // phi
  plant.C(1, 0) = 1.0;  // theta
  plant.C(2, 7) = 1.0;  // psi
  return plant;
}

enum class SolveOutcome { solved, numerical_error, config_error, bad };

// Tallies outcomes; a `bad` one (other exception, non-finite or
// non-stabilising answer) fails the test with its description.
struct Tally {
  std::map<SolveOutcome, int> counts;
  void run(const std::string& what, const std::function<bool()>& call) {
    SolveOutcome outcome = SolveOutcome::bad;
    std::string detail;
    try {
      outcome = call() ? SolveOutcome::solved : SolveOutcome::bad;
      if (outcome == SolveOutcome::bad) detail = "returned a non-finite or non-stabilising result";
    } catch (const NumericalError&) {
      outcome = SolveOutcome::numerical_error;
    } catch (const ConfigError&) {
      outcome = SolveOutcome::config_error;
    } catch (const std::exception& e) {
      detail = std::string("untyped exception: ") + e.what();
    }
    ++counts[outcome];
    if (outcome == SolveOutcome::bad) ADD_FAILURE() << what << ": " << detail;
  }
  void print(const std::string& name) const {
    auto get = [&](SolveOutcome o) { return counts.count(o) ? counts.at(o) : 0; };
    std::cout << "[robustness] " << name << ": solved " << get(SolveOutcome::solved)
              << ", NumericalError " << get(SolveOutcome::numerical_error) << ", ConfigError "
              << get(SolveOutcome::config_error) << ", bad " << get(SolveOutcome::bad) << "\n";
  }
  [[nodiscard]] int total() const {
    int n = 0;
    for (const auto& [o, c] : counts) n += c;
    return n;
  }
};

// Inner LQI for weights n = 10^z (DEFINITION.md section 2): Q = diag(0..0, n1, n2, n3),
// R = n4 I. Returns true when the gain is finite and stabilising.
bool inner_lqi_ok(const InnerPlant& plant, const double (&z)[4]) {
  Matrix q = Matrix::Zero(11, 11);
  for (int i = 0; i < 3; ++i) q(8 + i, 8 + i) = std::pow(10.0, z[i]);
  const Matrix r = std::pow(10.0, z[3]) * Matrix::Identity(3, 3);
  const auto reg = control::lqi(plant.A, plant.B, plant.C, q, r);
  if (!reg.K.allFinite() || !reg.riccati.P.allFinite()) return false;
  const auto aug = control::lqi_augment(plant.A, plant.B, plant.C);
  return control::max_real_eigenvalue(aug.A - aug.B * reg.K) < 0.0;
}

// Outer LQI of DEFINITION.md section 3: p' = v, v' = a, integrators of p.
bool outer_lqi_ok(const double (&z)[4]) {
  Matrix a = Matrix::Zero(6, 6);
  a.block(0, 3, 3, 3).setIdentity();
  Matrix b = Matrix::Zero(6, 3);
  b.block(3, 0, 3, 3).setIdentity();
  Matrix c = Matrix::Zero(3, 6);
  c.block(0, 0, 3, 3).setIdentity();
  Matrix q = Matrix::Zero(9, 9);
  for (int i = 0; i < 3; ++i) q(6 + i, 6 + i) = std::pow(10.0, z[i]);
  const Matrix r = std::pow(10.0, z[3]) * Matrix::Identity(3, 3);
  const auto reg = control::lqi(a, b, c, q, r);
  if (!reg.K.allFinite()) return false;
  const auto aug = control::lqi_augment(a, b, c);
  return control::max_real_eigenvalue(aug.A - aug.B * reg.K) < 0.0;
}

TEST(RiccatiRobustness, InnerAndOuterLqiOverTheBoxAndFarBeyond) {
  const InnerPlant plant = inner_plant(heli::mettler_r50());
  Rng rng(7);
  Tally inside, beyond, extreme;
  for (int k = 0; k < 150; ++k) {
    double z[4];
    for (double& zi : z) zi = rng.uniform(-2.0, 4.0);
    inside.run("box", [&] { return inner_lqi_ok(plant, z) && outer_lqi_ok(z); });
  }
  for (int k = 0; k < 150; ++k) {
    double z[4];
    for (double& zi : z) zi = rng.uniform(-20.0, 20.0);
    beyond.run("[-20,20]", [&] { return inner_lqi_ok(plant, z) && outer_lqi_ok(z); });
  }
  // Corners up to 10^+-300 (finite) and beyond (10^400 = inf, 10^-400 = 0).
  const double corners[] = {-400.0, -300.0, -100.0, -40.0, 40.0, 100.0, 300.0, 400.0};
  for (double hi : corners)
    for (double lo : corners) {
      const double z[4] = {hi, hi, hi, lo};
      const double z2[4] = {hi, lo, hi, lo};
      extreme.run("corner", [&] { return inner_lqi_ok(plant, z); });
      extreme.run("corner", [&] { return inner_lqi_ok(plant, z2); });
      extreme.run("corner", [&] { return outer_lqi_ok(z); });
    }
  inside.print("inner+outer LQI, z in [-2,4]");
  beyond.print("inner+outer LQI, z in [-20,20]");
  extreme.print("LQI, z corners up to +-400");
  // Inside the box the design exists (DEFINITION.md section 5 property).
  EXPECT_EQ(inside.counts[SolveOutcome::solved], inside.total());
}

TEST(RiccatiRobustness, NonFiniteAndIndefiniteWeightsAreTypedErrors) {
  const InnerPlant plant = inner_plant(heli::mettler_r50());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Tally tally;
  const auto aug = control::lqi_augment(plant.A, plant.B, plant.C);
  const Matrix q = Matrix::Identity(11, 11);
  const Matrix r = Matrix::Identity(3, 3);
  for (double bad : {nan, inf, -inf, 0.0, -1.0, 1e-320}) {
    Matrix r_bad = r;
    r_bad(1, 1) = bad;
    tally.run("R entry " + std::to_string(bad), [&] {
      const auto s = control::solve_care(aug.A, aug.B, q, r_bad);
      return s.P.allFinite();
    });
    Matrix q_bad = q;
    q_bad(9, 9) = bad;
    tally.run("Q entry " + std::to_string(bad), [&] {
      const auto s = control::solve_care(aug.A, aug.B, q_bad, r);
      return s.P.allFinite() && s.closed_loop_max_real < 0.0;
    });
    Matrix a_bad = aug.A;
    a_bad(3, 2) = bad;
    tally.run("A entry " + std::to_string(bad), [&] {
      const auto s = control::solve_care(a_bad, aug.B, q, r);
      return s.P.allFinite() && s.closed_loop_max_real < 0.0;
    });
  }
  // Wrong shapes are configuration errors.
  tally.run("shapes", [&] {
    (void)control::solve_care(aug.A, aug.B, Matrix::Identity(5, 5), r);
    return true;
  });
  tally.print("non-finite / indefinite / shape-mismatched weights");
  EXPECT_EQ(tally.counts[SolveOutcome::bad], 0);
}

// Models far from the R-50: every parameter scaled by a log-uniform factor in
// [1e-6, 1e6] with a random sign, and the whole model scaled by 1e+-8.
TEST(RiccatiRobustness, IllConditionedModels) {
  Rng rng(11);
  Tally tally;
  const double z[4] = {3.0, 3.0, 3.0, 0.0};
  for (int k = 0; k < 120; ++k) {
    heli::Model model = heli::mettler_r50();
    for (auto& v : model.values) {
      v *= std::pow(10.0, rng.uniform(-6.0, 6.0));
      if (rng.uniform() < 0.2) v = -v;
    }
    tally.run("random model " + std::to_string(k),
              [&] { return inner_lqi_ok(inner_plant(model), z); });
  }
  for (double scale : {1e-8, 1e-4, 1e4, 1e8}) {
    heli::Model model = heli::mettler_r50();
    for (auto& v : model.values) v *= scale;
    tally.run("scaled model", [&] { return inner_lqi_ok(inner_plant(model), z); });
  }
  tally.print("ill-conditioned models (inner LQI)");
  EXPECT_EQ(tally.counts[SolveOutcome::bad], 0);
}

// A model file whose flapping has no cyclic control (A_lat = A_lon = B_lat =
// B_lon = 0): the unstable hover pair cannot be reached from any input, so no
// stabilising gain exists and the design must say so with a typed error.
TEST(RiccatiRobustness, ModelFileWithUncontrollableModeIsATypedError) {
  json document = heli::model_to_json(heli::mettler_r50());
  for (const char* name : {"A_lat", "A_lon", "B_lat", "B_lon"})
    document["parameters"][name]["value"] = 0.0;
  const heli::Model model = heli::model_from_json(document, "uncontrollable.json");
  const InnerPlant plant = inner_plant(model);
  const double z[4] = {3.0, 3.0, 3.0, 0.0};
  EXPECT_THROW((void)inner_lqi_ok(plant, z), NumericalError);

  // Yaw without pedal authority: psi and its integrator cannot be steered.
  json no_pedal = heli::model_to_json(heli::mettler_r50());
  no_pedal["parameters"]["N_ped"]["value"] = 0.0;
  const InnerPlant yawless = inner_plant(heli::model_from_json(no_pedal, "no-pedal.json"));
  EXPECT_THROW((void)inner_lqi_ok(yawless, z), NumericalError);
}

// Kalman filter of DEFINITION.md section 6 (G = B_in, Q_f = rho I, R_f = I) as rho
// grows by decades far past what loop transfer recovery uses.
TEST(RiccatiRobustness, KalmanGainOverRhoDecades) {
  const InnerPlant plant = inner_plant(heli::mettler_r50());
  Tally tally;
  for (int decade = -30; decade <= 30; decade += 2) {
    const double rho = std::pow(10.0, decade);
    tally.run("rho 1e" + std::to_string(decade), [&] {
      const auto est = control::kalman_gain(plant.A, plant.C, plant.B, rho * Matrix::Identity(3, 3),
                                            Matrix::Identity(3, 3));
      return est.L.allFinite() && control::max_real_eigenvalue(plant.A - est.L * plant.C) < 0.0;
    });
  }
  tally.print("Kalman gain, rho = 1e-30..1e30");
  EXPECT_EQ(tally.counts[SolveOutcome::bad], 0);
}

// Discretisation of a stiff / huge closed loop: expm must stay finite or
// report an error.
TEST(RiccatiRobustness, ZeroOrderHoldOfStiffSystems) {
  const InnerPlant plant = inner_plant(heli::mettler_r50());
  Tally tally;
  for (double scale : {1.0, 1e3, 1e6, 1e9, 1e12}) {
    tally.run("zoh scale", [&] {
      const auto d = control::c2d_zoh(-scale * Matrix::Identity(8, 8) + plant.A, plant.B, 0.01);
      return d.Phi.allFinite() && d.Gamma.allFinite();
    });
  }
  tally.print("zero-order hold of stiff systems");
  EXPECT_EQ(tally.counts[SolveOutcome::bad], 0);
}

// c2d_zoh must not turn a NaN input into NaN matrices (expm would propagate
// it): a non-finite entry of A or B, and an
// exponential that overflows, are NumericalErrors naming the entry.
TEST(RiccatiRobustness, ZeroOrderHoldOfNaNMatrixIsATypedError) {
  const InnerPlant plant = inner_plant(heli::mettler_r50());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    Matrix a, b;
    std::string fragment;
  };
  std::vector<Case> cases;
  for (const double bad : {nan, inf, -inf}) {
    Matrix a = plant.A;
    a(2, 1) = bad;
    cases.push_back({a, plant.B, "A(2,1) = " + std::to_string(bad) + " is not finite"});
    Matrix b = plant.B;
    b(0, 2) = bad;
    cases.push_back({plant.A, b, "B(0,2) = " + std::to_string(bad) + " is not finite"});
  }
  // Finite, but exp(A dt) overflows: A = 1e3 I, dt = 1 (e^1000 > DBL_MAX).
  cases.push_back({Matrix::Identity(3, 3) * 1e3, Matrix::Ones(3, 1), "overflowed"});
  int typed = 0;
  for (const auto& c : cases) {
    try {
      const auto d = control::c2d_zoh(c.a, c.b, c.fragment == "overflowed" ? 1.0 : 0.01);
      ADD_FAILURE() << "no error; Phi finite: " << d.Phi.allFinite() << " (" << c.fragment << ")";
    } catch (const NumericalError& e) {
      ++typed;
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("c2d_zoh: ", 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(typed, 7);
  // The untouched plant still discretises to finite matrices.
  const auto ok = control::c2d_zoh(plant.A, plant.B, 0.01);
  EXPECT_TRUE(ok.Phi.allFinite() && ok.Gamma.allFinite());
}

}  // namespace
}  // namespace optbench::reliability
