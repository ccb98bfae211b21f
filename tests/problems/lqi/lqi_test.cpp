// lqi-tuning: the fitness against closed-form sums (first-order plant), an
// independent scipy implementation (data/reference.py -> reference.json), the
// reference simulation; validation messages; penalties; the registry entry.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../control/controller_json.hpp"
#include "../../../control/controller_writers.hpp"
#include "../../../control/margins.hpp"
#include "../../../core/errors.hpp"
#include "../../../problems/lqi/lqi_problem.hpp"
#include "../../../problems/registry.hpp"
#include "tests/support/checked_run.hpp"
#include "tests/support/controller_formats.hpp"

namespace {

using namespace optbench;
using namespace optbench::lqi;
using nlohmann::json;

std::string source_dir() { return OPTBENCH_TEST_SOURCE_DIR; }
std::string plant_path(const std::string& name) { return source_dir() + "/models/plants/" + name; }

// x' = -a x + b u, y = x; groups q_x, q_int, r; one step of amplitude R.
json first_order(double a, double b, double amplitude) {
  return {{"format", "optbench-lqi-plant/1"},
          {"states", {"x"}},
          {"inputs", {"u"}},
          {"outputs", {"y"}},
          {"A", {{-a}}},
          {"B", {{b}}},
          {"C", {{1.0}}},
          {"tracked", {"y"}},
          {"weights",
           {{"groups",
             {{{"name", "q_x"}, {"states", {"x"}}},
              {{"name", "q_int"}, {"states", {"int_y"}}},
              {{"name", "r"}, {"inputs", {"u"}}}}}}},
          {"experiments",
           {{"steps", {{{"output", "y"}, {"amplitude", amplitude}}}},
            {"duration", 20.0},
            {"sample_time", 0.01}}}};
}

// sum_{k=1}^N rho^k and sum_{k=1}^N k rho^k.
double s0(double rho, int n) { return rho * (1.0 - std::pow(rho, n)) / (1.0 - rho); }
double s1(double rho, int n) {
  return rho * (1.0 - (n + 1) * std::pow(rho, n) + n * std::pow(rho, n + 1)) /
         ((1.0 - rho) * (1.0 - rho));
}

TEST(LqiClosedForm, FirstOrderPlantMatchesAnalyticSums) {
  // Chang-Letov: the closed loop is s^2 + alpha1 s + alpha0 with
  // alpha0 = b sqrt(q_i/r), alpha1^2 = 2 alpha0 + a^2 + q_x b^2 / r; the step
  // error e(t) = R (l2 e^{l1 t} - l1 e^{l2 t}) / (l2 - l1) (overdamped: e > 0)
  // and u = (x' + a x) / b, so ITAE and effort are geometric sums. The
  // steady input is u_ss = a R / b (the c0 term): the default effort charges
  // u - u_ss, effort_on "input" charges u itself.
  const double a = 2.0, b = 3.0, amplitude = 1.5;
  const LqiPlant plant = plant_from_json(first_order(a, b, amplitude), "test");
  const LqiEvaluator evaluator(plant);
  LqiPlant on_input = plant;
  on_input.effort_on = EffortOn::input;
  const LqiEvaluator input_evaluator(on_input);
  const int n = plant.samples;
  const double dt = plant.sample_time;
  for (const auto& zs : {std::array<double, 3>{0.0, 0.0, 0.0},
                         {1.0, 0.5, -0.5},
                         {2.0, 1.0, 0.0},
                         {1.5, 1.5, -1.0},
                         {0.5, -1.0, 0.3}}) {
    const double qx = std::pow(10.0, zs[0]), qi = std::pow(10.0, zs[1]), r = std::pow(10.0, zs[2]);
    const double alpha0 = b * std::sqrt(qi / r);
    const double alpha1 = std::sqrt(2.0 * alpha0 + a * a + qx * b * b / r);
    const double disc = alpha1 * alpha1 - 4.0 * alpha0;
    ASSERT_GT(disc, 0.0) << "the case must be overdamped";
    const double l1 = 0.5 * (-alpha1 + std::sqrt(disc)), l2 = 0.5 * (-alpha1 - std::sqrt(disc));
    const double rho1 = std::exp(l1 * dt), rho2 = std::exp(l2 * dt);
    const double itae = dt * dt * amplitude / (l2 - l1) * (l2 * s1(rho1, n) - l1 * s1(rho2, n));
    const double c0 = a, c1 = (-l1 * l2 - a * l2) / (l2 - l1), c2 = (l1 * l2 + a * l1) / (l2 - l1);
    const double effort = dt * (amplitude / b) * (amplitude / b) *
                          (c1 * c1 * s0(rho1 * rho1, n) + 2.0 * c1 * c2 * s0(rho1 * rho2, n) +
                           c2 * c2 * s0(rho2 * rho2, n));
    const double input_effort =
        effort + dt * (amplitude / b) * (amplitude / b) *
                     (c0 * c0 * n + 2.0 * c0 * c1 * s0(rho1, n) + 2.0 * c0 * c2 * s0(rho2, n));
    const Eigen::Vector3d z(zs[0], zs[1], zs[2]);
    const LqiDesign d = design_lqi(plant, z);
    ASSERT_TRUE(d.ok) << d.failure;
    EXPECT_NEAR(d.K(0, 0), (alpha1 - a) / b, 1e-9 * (1.0 + std::abs(d.K(0, 0))));
    EXPECT_NEAR(d.K(0, 1), std::sqrt(qi / r), 1e-9 * std::sqrt(qi / r));
    const LqiFitness f = evaluator.evaluate(z);
    ASSERT_EQ(f.outcome, LqiFitness::Outcome::ok);
    EXPECT_NEAR(f.itae, itae, 1e-9 * itae) << zs[0] << " " << zs[1] << " " << zs[2];
    EXPECT_NEAR(f.effort, effort, 1e-9 * effort);
    EXPECT_NEAR(f.f, itae + effort, 1e-9 * (itae + effort));
    const LqiFitness g = input_evaluator.evaluate(z);
    EXPECT_EQ(g.itae, f.itae);
    EXPECT_NEAR(g.effort, input_effort, 1e-9 * input_effort);
    EXPECT_NEAR(f.max_real_eig, l1, 1e-9);
  }
}

TEST(LqiReference, MatchesIndependentScipyImplementation) {
  std::ifstream in(source_dir() + "/tests/problems/lqi/data/reference.json");
  ASSERT_TRUE(in) << "reference.json missing";
  const json reference = json::parse(in);
  ASSERT_GE(reference.at("cases").size(), 9u);
  for (const auto& c : reference.at("cases")) {
    const auto name = c.at("plant").get<std::string>();
    const LqiPlant plant = load_plant_file(plant_path(name));
    const auto zs = c.at("z").get<std::vector<double>>();
    const Eigen::Map<const Eigen::VectorXd> z(zs.data(), static_cast<Eigen::Index>(zs.size()));
    const LqiFitness f = LqiEvaluator(plant).evaluate(z);
    ASSERT_EQ(f.outcome, LqiFitness::Outcome::ok) << name;
    const double expected = c.at("f").get<double>();
    EXPECT_NEAR(f.f, expected, 1e-8 * expected) << name << " at z = " << c.at("z").dump();
    EXPECT_NEAR(f.itae, c.at("itae").get<double>(), 1e-8 * expected) << name;
    EXPECT_NEAR(f.effort, c.at("effort").get<double>(), 1e-8 * expected) << name;
    const LqiDesign d = design_lqi(plant, z);
    const auto k = c.at("K");
    for (Eigen::Index i = 0; i < d.K.rows(); ++i)
      for (Eigen::Index j = 0; j < d.K.cols(); ++j) {
        const double kij = k.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j));
        EXPECT_NEAR(d.K(i, j), kij, 1e-7 * d.K.cwiseAbs().maxCoeff()) << name;
      }
  }
}

TEST(LqiFastPath, AgreesWithSampleBySampleSimulation) {
  for (const char* name :
       {"dc-motor-position.json", "inverted-pendulum-cart.json", "quadrotor-hover.json"}) {
    const LqiPlant plant = load_plant_file(plant_path(name));
    const LqiProblem problem(plant);
    const Bounds b = problem.bounds();
    for (double t : {0.2, 0.5, 0.8}) {
      const Eigen::VectorXd z = b.lower + t * (b.upper - b.lower);
      const LqiDesign d = design_lqi(plant, z);
      ASSERT_TRUE(d.ok) << name << ": " << d.failure;
      if (!d.stable) continue;
      const LqiFitness fast = problem.evaluator().evaluate(z);
      const LqiFitness slow = fitness_by_simulation(plant, d);
      EXPECT_NEAR(fast.f, slow.f, 1e-9 * slow.f) << name << " t = " << t;
      EXPECT_EQ(problem.evaluate(z), fast.f);
    }
  }
}

TEST(LqiFastPath, PartialLastBlockAndAmplitudeScaling) {
  // 1234 samples is not a multiple of the 40-sample block; F is quadratic
  // in effort and linear in ITAE, so doubling the amplitude scales them.
  json doc = first_order(1.0, 1.0, 1.0);
  doc["experiments"]["duration"] = 12.34;
  const LqiPlant one = plant_from_json(doc, "test");
  EXPECT_EQ(one.samples, 1234);
  doc["experiments"]["steps"][0]["amplitude"] = 2.0;
  const LqiPlant two = plant_from_json(doc, "test");
  const Eigen::Vector3d z(0.3, 0.7, -0.2);
  const LqiFitness f1 = LqiEvaluator(one).evaluate(z), f2 = LqiEvaluator(two).evaluate(z);
  EXPECT_NEAR(f2.itae, 2.0 * f1.itae, 1e-12 * f2.itae);
  EXPECT_NEAR(f2.effort, 4.0 * f1.effort, 1e-12 * f2.effort);
  const LqiFitness slow = fitness_by_simulation(one, design_lqi(one, z));
  EXPECT_NEAR(f1.f, slow.f, 1e-10 * slow.f);
}

TEST(LqiDesignProperties, ScalingAllWeightsLeavesGainUnchanged) {
  // Every diagonal entry of Q and R is in a group: adding one constant to all
  // exponents scales Q and R together, so K (and F) do not change.
  const LqiPlant plant = load_plant_file(plant_path("inverted-pendulum-cart.json"));
  const Eigen::Vector4d z(1.0, 0.5, 2.0, -0.5);
  const LqiDesign d1 = design_lqi(plant, z);
  const LqiDesign d2 = design_lqi(plant, (z.array() + 0.7).matrix());
  ASSERT_TRUE(d1.ok && d2.ok);
  EXPECT_LT((d1.K - d2.K).cwiseAbs().maxCoeff(), 1e-8 * d1.K.cwiseAbs().maxCoeff());
  EXPECT_LT(d1.riccati_residual, 1e-10);
}

TEST(LqiPenalties, UncontrollableUnstableModeIsADesignFailure) {
  // A second state x2' = x2 that no input reaches: no stabilising solution.
  json doc = first_order(1.0, 1.0, 1.0);
  doc["states"] = {"x", "x2"};
  doc["A"] = {{-1.0, 0.0}, {0.0, 1.0}};
  doc["B"] = {{1.0}, {0.0}};
  doc["C"] = {{1.0, 0.0}};
  const LqiPlant plant = plant_from_json(doc, "test");
  const LqiFitness f = LqiEvaluator(plant).evaluate(Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(f.outcome, LqiFitness::Outcome::design_failed);
  EXPECT_EQ(f.f, design_failure_penalty);
  EXPECT_FALSE(design_lqi(plant, Eigen::Vector3d(0.0, 0.0, 0.0)).ok);
}

TEST(LqiPenalties, SlowUncontrollableModeIsUnstable) {
  // A stable mode at -2e-7 that no input reaches: the Riccati solution exists
  // and stabilises, but the closed loop keeps the mode (check 2).
  json doc = first_order(1.0, 1.0, 1.0);
  doc["states"] = {"x", "x2"};
  doc["A"] = {{-1.0, 0.0}, {0.0, -2e-7}};
  doc["B"] = {{1.0}, {0.0}};
  doc["C"] = {{1.0, 0.0}};
  const LqiPlant plant = plant_from_json(doc, "test");
  const LqiFitness f = LqiEvaluator(plant).evaluate(Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(f.outcome, LqiFitness::Outcome::unstable);
  EXPECT_EQ(f.f, instability_penalty);  // 1e6 (1 + max(0, -2e-7))
  EXPECT_NEAR(f.max_real_eig, -2e-7, 1e-9);
  EXPECT_TRUE(std::isfinite(f.f));
}

TEST(LqiPenalties, ExtremeExponentsStayFinite) {
  const LqiProblem problem(load_plant_file(plant_path("quadrotor-hover.json")));
  const Bounds b = problem.bounds();
  for (int corner = 0; corner < 128; corner += 9) {
    Eigen::VectorXd z(b.dimension());
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = (corner >> i) & 1 ? b.upper(i) : b.lower(i);
    EXPECT_TRUE(std::isfinite(problem.evaluate(z)));
  }
  Eigen::VectorXd far = Eigen::VectorXd::Constant(b.dimension(), 250.0);
  far(5) = -250.0;
  EXPECT_TRUE(std::isfinite(problem.evaluate(far)));
}

// Expects a ConfigError whose message contains `needle`.
void expect_error(const json& doc, const std::string& needle) {
  try {
    (void)plant_from_json(doc, "plant file 'p.json'");
    ADD_FAILURE() << "no error for " << needle;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plant file 'p.json'"), std::string::npos) << e.what();
  }
}

TEST(LqiValidation, ErrorsNameTheJsonPath) {
  const json good = first_order(1.0, 1.0, 1.0);
  EXPECT_NO_THROW((void)plant_from_json(good, "x"));
  auto with = [&](const json::json_pointer& where, const json& value) {
    json d = good;
    d[where] = value;
    return d;
  };
  expect_error(with("/format"_json_pointer, "other"),
               "plant.format must be \"optbench-lqi-plant/1\", got \"other\"");
  expect_error(with("/A"_json_pointer, json::array({json::array({1.0, 2.0})})),
               "plant.A[0]: expected a row of 1 numbers");
  expect_error(with("/A/0/0"_json_pointer, "x"), "plant.A[0][0] must be a number, got \"x\"");
  expect_error(with("/B"_json_pointer, json::array({json::array({1.0}), json::array({1.0})})),
               "plant.B: expected 1x1");
  expect_error(with("/tracked/0"_json_pointer, "nope"),
               "plant.tracked[0]: unknown output \"nope\"");
  expect_error(with("/weights/groups/0/states/0"_json_pointer, "q"),
               "plant.weights.groups[0].states[0]: unknown state \"q\"");
  expect_error(with("/weights/groups/1/states/0"_json_pointer, "x"),
               "plant.weights.groups[1].states[0]: state \"x\" is already in group 0");
  expect_error(with("/weights/groups/0/bounds"_json_pointer, json::array({3.0, 1.0})),
               "plant.weights.groups[0].bounds: lower must be below upper");
  expect_error(with("/weights/fixed_inputs"_json_pointer, json{{"u", 0.0}}),
               "plant.weights.fixed_inputs.u: weight must be > 0, got 0.0");
  expect_error(with("/experiments/steps/0/output"_json_pointer, "x"),
               "plant.experiments.steps[0].output: unknown tracked output \"x\"");
  expect_error(with("/experiments/sample_time"_json_pointer, 0.003),
               "plant.experiments.duration: duration / sample_time");
  expect_error(with("/experiments/steps/0/amplitude"_json_pointer, 0.0),
               "plant.experiments.steps[0].amplitude: must not be 0");
  expect_error(with("/fitness"_json_pointer, json{{"itae", -1.0}}),
               "plant.fitness.itae: must be >= 0, got -1.0");
  expect_error(with("/colour"_json_pointer, "red"), "plant: unknown key 'colour'");
  expect_error(with("/states"_json_pointer, json::array({"x", "x"})),
               "plant.states[1]: duplicate name \"x\"");
  json two_tracked = good;
  two_tracked["outputs"] = {"y", "y2"};
  two_tracked["C"] = {{1.0}, {2.0}};
  two_tracked["tracked"] = {"y", "y2"};
  expect_error(two_tracked, "2 tracked outputs but only 1 inputs");
  json no_d = good;
  no_d.erase("weights");
  expect_error(no_d, "plant.weights is required but missing");
}

TEST(LqiPlantFile, RoundTripsThroughJson) {
  for (const char* name :
       {"dc-motor-position.json", "inverted-pendulum-cart.json", "quadrotor-hover.json"}) {
    const LqiPlant a = load_plant_file(plant_path(name));
    const LqiPlant b = plant_from_json(plant_to_json(a), "round trip");
    EXPECT_EQ(a.augmented_states, b.augmented_states);
    EXPECT_EQ(a.A, b.A);
    EXPECT_EQ(a.B, b.B);
    EXPECT_EQ(a.samples, b.samples);
    const Eigen::VectorXd z =
        LqiProblem(a).bounds().lower * 0.3 + LqiProblem(a).bounds().upper * 0.7;
    EXPECT_EQ(LqiEvaluator(a).evaluate(z).f, LqiEvaluator(b).evaluate(z).f) << name;
  }
  EXPECT_THROW((void)load_plant_file(plant_path("no-such-plant.json")), ConfigError);
}

// Plant files are outside input: bounded nesting depth and size, duplicate
// keys refused, and messages that quote long keys by a short prefix only.
TEST(LqiPlantFile, DeepHugeAndDuplicateInputsAreConfigErrors) {
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
  };
  auto message_of = [](const std::string& path) {
    try {
      (void)load_plant_file(path);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // 60,000 levels would overflow the stack of every recursive consumer.
  const std::string deep =
      message_of(write("deep.json", "{\"format\": \"optbench-lqi-plant/1\", \"states\": " +
                                        std::string(60000, '[') + std::string(60000, ']') + "}"));
  EXPECT_NE(deep.find("nested deeper than 128"), std::string::npos) << deep;
  // /dev/zero has no end: the read stops at the size limit.
  const std::string zero = message_of("/dev/zero");
  EXPECT_NE(zero.find("larger than the limit"), std::string::npos) << zero;
  json twice = first_order(1.0, 1.0, 1.0);
  std::string text = twice.dump();
  text.insert(1, "\"states\": [\"q\"], ");
  const std::string dup = message_of(write("dup.json", text));
  EXPECT_NE(dup.find("duplicate key 'states'"), std::string::npos) << dup;
  // A 1 MB unknown key is quoted by its first characters and its size.
  json big = first_order(1.0, 1.0, 1.0);
  big[std::string(1'000'000, 'k')] = 1;
  const std::string unknown = message_of(write("big-key.json", big.dump()));
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown.substr(0, 400);
  EXPECT_LT(unknown.size(), 1000u);
  json big_name = first_order(1.0, 1.0, 1.0);
  big_name["tracked"] = {std::string(1'000'000, 'y')};
  const std::string unknown_output = message_of(write("big-name.json", big_name.dump()));
  EXPECT_NE(unknown_output.find("plant.tracked[0]: unknown output"), std::string::npos)
      << unknown_output.substr(0, 400);
  EXPECT_LT(unknown_output.size(), 1000u);
}

TEST(LqiRegistry, MakesTheProblemFromOptions) {
  const auto problem =
      problem_registry().make("lqi-tuning", json{{"plant", plant_path("quadrotor-hover.json")}});
  EXPECT_EQ(problem->name(), "lqi-tuning");
  EXPECT_EQ(problem->dimension(), 7);
  EXPECT_EQ(problem->bounds().lower(5), -4.0);
  EXPECT_THROW((void)problem_registry().make("lqi-tuning", json::object()), ConfigError);
  EXPECT_THROW((void)problem_registry().make("lqi-tuning", json{{"plnt", "x"}}), ConfigError);
}

TEST(LqiThreads, SameValueFromEveryThread) {
  const LqiProblem problem(load_plant_file(plant_path("quadrotor-hover.json")));
  const Eigen::VectorXd z = 0.5 * (problem.bounds().lower + problem.bounds().upper);
  const double expected = problem.evaluate(z);
  double values[4] = {};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { values[t] = problem.evaluate(z); });
  for (auto& th : threads) th.join();
  for (double v : values) EXPECT_EQ(v, expected);
}

}  // namespace

namespace {

TEST(LqiExport, ControllerBlockHasTheLqrLoopMargins) {
  // LQI is LQR of the augmented plant with diagonal R, so each loop broken at
  // a plant input keeps LQR's guarantee: gain margin [1/2, inf), phase margin
  // >= 60 deg (Safonov & Athans, IEEE TAC 22(2), 1977).
  for (const char* file : {"quadrotor-hover.json", "dc-motor-position.json"}) {
    const LqiPlant plant = load_plant_file(plant_path(file));
    const LqiProblem problem(plant);
    const Eigen::VectorXd z = 0.4 * problem.bounds().lower + 0.6 * problem.bounds().upper;
    const json d = problem.describe(z);
    ASSERT_EQ(d.at("outcome"), "ok") << file;
    const json& margins = d.at("controller").at("margins");
    ASSERT_EQ(margins.size(), static_cast<std::size_t>(plant.m())) << file;
    for (std::size_t i = 0; i < margins.size(); ++i) {
      const json& m = margins[i];
      EXPECT_EQ(m.at("input"), plant.inputs[i]);
      EXPECT_TRUE(m.at("gain_margin_upper").is_null()) << file << " " << m;
      EXPECT_LE(m.at("gain_margin_lower").get<double>(), 0.5 + 1e-9) << file << " " << m;
      EXPECT_GE(m.at("phase_margin_deg").get<double>(), 60.0 - 1e-6) << file << " " << m;
      EXPECT_GT(m.at("disk_margin_alpha").get<double>(), 0.0) << file << " " << m;
    }
  }
}

TEST(LqiExport, ControllerBlockReproducesF) {
  const LqiPlant plant = load_plant_file(plant_path("quadrotor-hover.json"));
  const LqiProblem problem(plant);
  const Eigen::VectorXd z = 0.4 * problem.bounds().lower + 0.6 * problem.bounds().upper;
  const json c = problem.describe(z).at("controller");
  const auto& m = c.at("matrices");
  const Eigen::MatrixXd phi = control::named_matrix_values(m.at("Phi"));
  const Eigen::MatrixXd gamma = control::named_matrix_values(m.at("Gamma"));
  const Eigen::MatrixXd cc = control::named_matrix_values(m.at("C_cl"));
  EXPECT_EQ(m.at("K").at("columns").size(), 16u);
  EXPECT_EQ(m.at("K").at("rows"), json({"dT", "tau_x", "tau_y", "tau_z"}));
  const int p = plant.p();
  double f = 0.0;
  for (const auto& step : plant.steps) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(p), x = Eigen::VectorXd::Zero(phi.rows());
    r(step.tracked) = step.amplitude;
    for (int k = 1; k <= plant.samples; ++k) {
      x = phi * x + gamma * r;
      const Eigen::VectorXd y = cc * x;
      f += plant.sample_time * ((k * plant.sample_time) * (r - y.head(p)).cwiseAbs().sum() +
                                y.tail(plant.m()).squaredNorm());
    }
  }
  const double expected = c.at("weights").at("f").get<double>();
  EXPECT_EQ(expected, problem.evaluate(z));
  EXPECT_NEAR(f, expected, 1e-9 * expected);
}

TEST(LqiExport, EveryFormatCarriesStepMetricsMarginsAndThePlantInputMatrix) {
  // The JSON block has step metrics under python-control's names, the
  // plant's B and B_u (margins recomputable from the file), MATLAB-sign
  // gains; the .m (parsed) and .py (run) exports define exactly that block.
  const LqiPlant plant = load_plant_file(plant_path("dc-motor-position.json"));
  const LqiProblem problem(plant);
  const Eigen::VectorXd z = 0.4 * problem.bounds().lower + 0.6 * problem.bounds().upper;
  const json c = problem.describe(z).at("controller");
  ASSERT_EQ(c.at("step_info").size(), plant.steps.size());
  for (const auto& s : c.at("step_info")) {
    for (const char* key : {"RiseTime", "SettlingTime", "SettlingMin", "SettlingMax", "Overshoot",
                            "Undershoot", "Peak", "PeakTime", "SteadyStateValue"})
      EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_NEAR(s.at("SteadyStateValue").get<double>(), plant.steps[0].amplitude, 1e-9);
  }
  const auto& m = c.at("matrices");
  EXPECT_EQ(control::named_matrix_values(m.at("B_plant")), plant.B);
  const LqiDesign d = design_lqi(plant, z);
  EXPECT_EQ(control::named_matrix_values(m.at("K_i_matlab")), -d.K_i);
  const auto again = control::loop_at_a_time_margins(
      control::named_matrix_values(m.at("A_cl")), control::named_matrix_values(m.at("B_u")),
      control::named_matrix_values(m.at("C_cl")).bottomRows(plant.m()));
  EXPECT_NEAR(again[0].phase_margin_deg, c.at("margins")[0].at("phase_margin_deg").get<double>(),
              1e-9);
  EXPECT_EQ(optbench::testing::matlab_export_content(control::controller_to_matlab(c)), c);
  const std::string python = optbench::testing::python_with_numpy();
  if (python.empty()) GTEST_SKIP() << "no python3 with numpy";
  EXPECT_EQ(optbench::testing::python_export_content(python, control::controller_to_python(c),
                                                     "optbench_lqi_export"),
            c);
}

// A mass on a spring, x'' = -4 x - 0.4 x' + F, tracking x: holding x = r
// needs the steady force F = 4 r.
json mass_spring(const std::string& effort_on) {
  return {{"format", "optbench-lqi-plant/1"},
          {"states", {"x", "v"}},
          {"inputs", {"F"}},
          {"outputs", {"x"}},
          {"A", {{0.0, 1.0}, {-4.0, -0.4}}},
          {"B", {{0.0}, {1.0}}},
          {"C", {{1.0, 0.0}}},
          {"tracked", {"x"}},
          {"weights",
           {{"groups",
             {{{"name", "q_x"}, {"states", {"x"}}},
              {{"name", "q_v"}, {"states", {"v"}}},
              {{"name", "q_int"}, {"states", {"int_x"}}},
              {{"name", "r"}, {"inputs", {"F"}}}}}}},
          {"experiments", {{"steps", {{{"output", "x"}, {"amplitude", 1.0}}}}}},
          {"fitness", {{"effort_on", effort_on}}}};
}

TEST(LqiEffort, IntegratingPlantsGiveTheSameFBitForBit) {
  // u_ss = 0 for the example plants (positions and angles), exactly: the
  // deviation effort equals the input effort (effort_on "input") to the last bit.
  for (const char* file :
       {"dc-motor-position.json", "inverted-pendulum-cart.json", "quadrotor-hover.json"}) {
    LqiPlant deviation = load_plant_file(plant_path(file));
    ASSERT_EQ(deviation.effort_on, EffortOn::deviation) << file;
    const auto u_ss = plant_steady_inputs(deviation);
    ASSERT_TRUE(u_ss.has_value()) << file;
    EXPECT_TRUE((u_ss->array() == 0.0).all()) << file;
    LqiPlant input = deviation;
    input.effort_on = EffortOn::input;
    const LqiProblem a(deviation), b(input);
    const Bounds box = a.bounds();
    for (int k = 1; k <= 4; ++k) {
      Eigen::VectorXd z(box.lower.size());
      for (Eigen::Index i = 0; i < z.size(); ++i) {
        const double t = std::fmod(0.37 * static_cast<double>((i + 1) * k), 1.0);
        z(i) = box.lower(i) + t * (box.upper(i) - box.lower(i));
      }
      EXPECT_EQ(a.evaluate(z), b.evaluate(z)) << file << " point " << k;
    }
  }
}

TEST(LqiEffort, DeviationEffortIsTheSimulatedSumAboutTheSteadyInput) {
  const LqiPlant plant = plant_from_json(mass_spring("deviation"), "spring");
  const auto u_ss = plant_steady_inputs(plant);
  ASSERT_TRUE(u_ss.has_value());
  EXPECT_NEAR((*u_ss)(0, 0), 4.0, 1e-12);
  Eigen::VectorXd z(4);
  z << 1.0, 0.0, 2.0, -1.0;
  const LqiDesign d = design_lqi(plant, z);
  const LqiFitness fast = LqiEvaluator(plant).evaluate(d);
  const LqiFitness reference = fitness_by_simulation(plant, d);
  EXPECT_NEAR(fast.effort, reference.effort, 1e-9 * reference.effort);
  // By hand: the sum of dt (u_k - 4)^2 over the simulated inputs.
  const LqiStepResponse s = simulate_step(plant, d, 0);
  double by_hand = 0.0;
  for (int k = 1; k <= plant.samples; ++k) by_hand += 0.01 * std::pow(s.inputs(0, k) - 4.0, 2);
  EXPECT_NEAR(fast.effort, by_hand, 1e-9 * by_hand);
  LqiPlant input = plant;
  input.effort_on = EffortOn::input;
  EXPECT_GT(LqiEvaluator(input).evaluate(d).effort, fast.effort + 0.9 * 16.0 * 20.0);
}

TEST(LqiEffort, ASpringPlantIsNoLongerTunedToTrackSlowly) {
  // Charged on u'u, the optimiser's best answer holds the input low by
  // tracking slowly (the slowest closed-loop pole near -0.05 rad/s); charged
  // on u - u_ss it tracks: the same DE run finds a loop whose slowest pole
  // is much faster.
  double slowest[2] = {0.0, 0.0};
  int i = 0;
  for (const char* on : {"input", "deviation"}) {
    const LqiProblem problem(plant_from_json(mass_spring(on), "spring"));
    const auto run = optbench::testing::checked_run("de", json::object(), problem, 1500, 1);
    const LqiDesign d = design_lqi(problem.evaluator().plant(), run.result.best_x);
    ASSERT_TRUE(d.stable) << on;
    slowest[i++] = d.max_real_eig;
  }
  EXPECT_GT(slowest[0], -0.2);
  EXPECT_LT(slowest[1], -1.0);
}

TEST(LqiEffort, TheOptionAndTheFileFieldAreChecked) {
  json bad = mass_spring("absolute");
  try {
    (void)plant_from_json(bad, "spring");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.fitness.effort_on: must be"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("absolute"), std::string::npos) << e.what();
  }
  EXPECT_EQ(
      plant_from_json(plant_to_json(plant_from_json(mass_spring("input"), "s")), "s").effort_on,
      EffortOn::input);
  const json options = {{"plant", plant_path("dc-motor-position.json")},
                        {"effort_on", "sometimes"}};
  try {
    (void)problem_registry().make("lqi-tuning", options);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("effort_on"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sometimes"), std::string::npos) << e.what();
  }
}

TEST(LqiRegistry, FilesTheListNamesExist) {
  // `optbench list` prints the registries' summaries and option help: every
  // models/... file they name must be in the tree.
  const std::regex file(R"(models/[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.json)");
  int named = 0;
  const auto check = [&](const std::string& text, const std::string& where) {
    for (std::sregex_iterator it(text.begin(), text.end(), file), end; it != end; ++it) {
      ++named;
      EXPECT_TRUE(std::filesystem::exists(source_dir() + "/" + it->str()))
          << where << ": " << it->str();
    }
  };
  for (const auto& entry : problem_registry().entries()) {
    check(entry.summary, entry.name);
    for (const auto& spec : entry.parameters) {
      check(spec.description, entry.name + "." + spec.name);
      for (const auto& c : spec.choices) check(c, entry.name + "." + spec.name);
    }
  }
  EXPECT_GT(named, 0);
}

}  // namespace
