// Tests of the bbob family against COCO's own stored numbers (see README in
// problems/bbob and the header of coco_regression_bbob.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <thread>

#include "../../../core/errors.hpp"
#include "../../../problems/bbob/bbob.hpp"

namespace {

using optbench::Vector;
using optbench::bbob::BbobProblem;

struct Case {
  long index;
  int function;
  long instance;
  int dimension;
  double value;
  std::vector<double> x;
};

std::filesystem::path data_dir() {
  const char* source = std::getenv("OPTBENCH_SOURCE_DIR");
  return std::filesystem::path(source ? source : ".") / "tests" / "problems" / "bbob";
}

std::vector<Case> load_cases() {
  std::ifstream in(data_dir() / "coco_regression_bbob.txt");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    Case c{};
    row >> c.index >> c.function >> c.instance >> c.dimension >> c.value;
    double v = 0.0;
    while (row >> v) c.x.push_back(v);
    cases.push_back(std::move(c));
  }
  return cases;
}

// COCO's regression-test comparison (code-experiments/test/regression-test/
// test_suites.py, _is_equal): |a - b| < 1e-9, or same sign and
// |a - b| / (|a| + |b|) < 2e-9.
bool coco_equal(double a, double b) {
  if (std::fabs(a - b) < 1e-9) return true;
  return a * b > 0 && std::fabs(a - b) / (std::fabs(a) + std::fabs(b)) < 2e-9;
}

TEST(BbobRegression, DataFileCoversAllFunctions) {
  const auto cases = load_cases();
  ASSERT_GE(cases.size(), 240u);
  std::vector<int> per_function(25, 0);
  for (const auto& c : cases) per_function[static_cast<std::size_t>(c.function)]++;
  for (int f = 1; f <= 24; ++f) EXPECT_GT(per_function[static_cast<std::size_t>(f)], 0) << "f" << f;
}

TEST(BbobRegression, MatchesCocoStoredValues) {
  const auto cases = load_cases();
  ASSERT_FALSE(cases.empty());
  const long instances[15] = {1, 2, 3, 4, 5, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60};
  const int dimensions[6] = {2, 3, 5, 10, 20, 40};
  std::vector<double> worst(25, 0.0);
  for (const auto& c : cases) {
    // COCO's problem index in suite "bbob", "year: 0000" (instances 1-5,51-60):
    // instance + 15 * function + 360 * dimension (0-based indices).
    const long d_idx = c.index / 360, f_idx = (c.index % 360) / 15, i_idx = c.index % 15;
    ASSERT_EQ(dimensions[d_idx], c.dimension) << c.index;
    ASSERT_EQ(f_idx + 1, c.function) << c.index;
    ASSERT_EQ(instances[i_idx], c.instance) << c.index;
    const BbobProblem p(c.function, c.instance, c.dimension);
    const double f = p.value(c.x.data());
    EXPECT_TRUE(coco_equal(f, c.value))
        << p.name() << " index " << c.index << ": " << f << " vs COCO " << c.value;
    const double rel = std::fabs(f - c.value) / std::max(std::fabs(c.value), 1e-300);
    worst[static_cast<std::size_t>(c.function)] =
        std::max(worst[static_cast<std::size_t>(c.function)], rel);
  }
  for (int f = 1; f <= 24; ++f)
    std::printf("f%d max relative deviation from COCO %.3g\n", f,
                worst[static_cast<std::size_t>(f)]);
}

// Where the formula has no rotation the values agree to about 1e-12 of the
// distance to the optimum value (plus the rounding of the stored 17 digits).
TEST(BbobRegression, UnrotatedFunctionsAgreeTo1e12OfPrecision) {
  const auto cases = load_cases();
  int checked = 0;
  for (const auto& c : cases) {
    if (c.function != 1 && c.function != 2 && c.function != 3 && c.function != 4 &&
        c.function != 5 && c.function != 8 && c.function != 20)
      continue;
    const BbobProblem p(c.function, c.instance, c.dimension);
    const double f = p.value(c.x.data());
    const double allowed = 1e-12 * std::fabs(c.value - p.f_opt()) + 4e-16 * std::fabs(c.value);
    EXPECT_LE(std::fabs(f - c.value), allowed) << p.name() << " index " << c.index;
    ++checked;
  }
  EXPECT_GE(checked, 50);
}

// IOHexperimenter's stored values (tests/cpp/problem/test_bbob_problem.cpp,
// problems_bbob5d: instance 1, D = 5, x = (0.1, 1, 2, 4, 5.4)), IOH's port
// of COCO's functions; it compares in single precision, we ask for 1e-9.
TEST(BbobReference, IohExperimenterInstance1Dimension5) {
  const double expected[24] = {
      161.17445568,       12653420.412225708, -97.06158297486468,  8845.53524810093,
      121.9133638725643,  423021.00682286796, 278.3290201933729,   4315.032550201522,
      95168.253629631741, 969025.0451803299,  20911310.769634742,  187251637.66430587,
      2198.7155122256763, 261.60997479957,    1103.1553337856833,  273.87870697835791,
      35.410739487431208, 107.64134358767826, -40.269198932753994, 49739.05388887795,
      116.29585727504872, -914.902473409051,  18.635078550302751,  1782.2733296400438};
  const double x[5] = {0.1, 1.0, 2.0, 4.0, 5.4};
  for (int f = 1; f <= 24; ++f) {
    const BbobProblem p(f, 1, 5);
    const double e = expected[f - 1];
    EXPECT_NEAR(p.value(x), e, 1e-9 * std::fabs(e)) << p.name();
  }
}

// f_opt of instance 1, as the BBOB 2009/2010 code reports it for every
// dimension (the instance-1 table reproduced in many ports of that code).
TEST(BbobReference, FoptOfInstance1) {
  const double fopt[24] = {79.48,  -209.88, -462.09, -462.09, -9.21, 35.9,    92.94,  149.15,
                           123.83, -54.94,  76.27,   -621.11, 29.97, -52.35,  1000.0, 71.35,
                           -16.94, -16.94,  -102.55, -546.5,  40.78, -1000.0, 6.87,   102.61};
  for (int f = 1; f <= 24; ++f)
    for (long d : {2L, 10L, 40L}) {
      const BbobProblem p(f, 1, d);
      EXPECT_DOUBLE_EQ(p.f_opt(), fopt[f - 1]) << p.name();
      EXPECT_EQ(p.known_optimum(), p.f_opt());
    }
}

TEST(BbobProperties, OptimumGivesFopt) {
  for (int f = 1; f <= 24; ++f)
    for (long instance : {1L, 2L, 5L, 51L, 101L})
      for (long d : {2L, 3L, 5L, 10L, 20L, 40L, 100L}) {
        const BbobProblem p(f, instance, d);
        const Vector& x = p.x_opt();
        ASSERT_EQ(x.size(), d);
        EXPECT_TRUE(p.bounds().contains(x)) << p.name();
        const double value = p.evaluate(x);
        // f20's reported optimum (COCO's 4.2096874633 / 2) is itself approximate.
        const double allowed = f == 20 ? 1e-6 : 1e-9;
        EXPECT_NEAR(value, p.f_opt(), allowed) << p.name();
        EXPECT_GE(value, p.f_opt() - 1e-9) << p.name();
      }
}

TEST(BbobProperties, SpecialCases) {
  for (long instance : {1L, 7L, 60L}) {
    const BbobProblem f5(5, instance, 10), f24(24, instance, 10), f20(20, instance, 10);
    const BbobProblem f17(17, instance, 10), f18(18, instance, 10), f3(3, instance, 10),
        f4(4, instance, 10);
    for (Eigen::Index i = 0; i < 10; ++i) {
      EXPECT_EQ(std::fabs(f5.x_opt()(i)), 5.0);    // a corner of the box
      EXPECT_EQ(std::fabs(f24.x_opt()(i)), 1.25);  // mu0 / 2
      EXPECT_EQ(std::fabs(f20.x_opt()(i)), 0.5 * 4.2096874633);
      EXPECT_EQ(f17.x_opt()(i), f18.x_opt()(i));  // f18 shares f17's seed
      // f4: |x_opt| on the 1st, 3rd, ... coordinate, otherwise f3's x_opt.
      EXPECT_EQ(f4.x_opt()(i), i % 2 == 0 ? std::fabs(f3.x_opt()(i)) : f3.x_opt()(i));
    }
    EXPECT_EQ(f17.f_opt(), f18.f_opt());
    EXPECT_EQ(BbobProblem(4, instance, 2).f_opt(), BbobProblem(3, instance, 2).f_opt());
  }
  // Linear slope: beyond the optimum corner the value stays at f_opt.
  const BbobProblem f5(5, 1, 3);
  Vector beyond = 2.0 * f5.x_opt();
  EXPECT_DOUBLE_EQ(f5.evaluate(beyond), f5.f_opt());
}

TEST(BbobProperties, NameBoundsAndDeterminism) {
  const BbobProblem p(7, 3, 10);
  EXPECT_EQ(p.name(), "bbob_f007_i03_d10");
  EXPECT_EQ(p.dimension(), 10);
  EXPECT_TRUE((p.bounds().lower.array() == -5.0).all());
  EXPECT_TRUE((p.bounds().upper.array() == 5.0).all());
  const BbobProblem again(7, 3, 10);
  const Vector x = Vector::LinSpaced(10, -4.0, 4.5);
  EXPECT_EQ(p.evaluate(x), again.evaluate(x));
}

TEST(BbobProperties, ConcurrentEvaluationIsThreadSafe) {
  for (int f : {7, 15, 21, 23, 24}) {
    const BbobProblem p(f, 2, 20);
    std::vector<Vector> points;
    std::vector<double> serial;
    for (int k = 0; k < 64; ++k) {
      points.push_back(Vector::LinSpaced(20, -5.0 + 0.1 * k, 5.0 - 0.05 * k));
      serial.push_back(p.evaluate(points.back()));
    }
    std::vector<double> parallel(points.size());
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        for (std::size_t k = static_cast<std::size_t>(t); k < points.size(); k += 4)
          parallel[k] = p.evaluate(points[k]);
      });
    for (auto& th : threads) th.join();
    EXPECT_EQ(parallel, serial) << "f" << f;
  }
}

TEST(BbobOptions, RegistryValidatesEveryField) {
  const auto entry = optbench::bbob::bbob_registry_entry();
  EXPECT_EQ(entry.name, "bbob");
  const auto p = entry.make(nlohmann::json{{"function", 12}, {"instance", 4}, {"dimension", 20}});
  EXPECT_EQ(p->name(), "bbob_f012_i04_d20");
  EXPECT_EQ(entry.make(nlohmann::json::object())->name(), "bbob_f001_i01_d10");
  const auto rejects = [&](const nlohmann::json& options, const std::string& field) {
    try {
      (void)entry.make(options);
      ADD_FAILURE() << "accepted " << options.dump();
    } catch (const optbench::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rejects({{"function", 0}}, "function");
  rejects({{"function", 25}}, "function");
  rejects({{"function", 2.5}}, "function");
  rejects({{"instance", 0}}, "instance");
  rejects({{"instance", -3}}, "instance");
  rejects({{"dimension", 1}}, "dimension");
  rejects({{"dimension", "10"}}, "dimension");
  rejects({{"dimension", optbench::bbob::kMaxDimension + 1}}, "dimension");
  rejects({{"dim", 10}}, "dim");
  EXPECT_THROW(BbobProblem(0, 1, 2), optbench::ConfigError);
  EXPECT_THROW(BbobProblem(1, 0, 2), optbench::ConfigError);
  EXPECT_THROW(BbobProblem(1, 1, 1), optbench::ConfigError);
  EXPECT_THROW((void)BbobProblem(1, 1, 3).evaluate(Vector::Zero(2)), optbench::ConfigError);
}

}  // namespace
