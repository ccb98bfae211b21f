#include "stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>

namespace optbench::stats {

double quantile(std::vector<double> v, double probability) {
  if (v.empty()) throw std::invalid_argument("quantile of an empty sample");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * probability;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Summary summarize(std::vector<double> v) {
  if (v.empty()) throw std::invalid_argument("summary of an empty sample");
  Summary s;
  s.n = v.size();
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.median = quantile(v, 0.5);
  s.q1 = quantile(v, 0.25);
  s.q3 = quantile(v, 0.75);
  // Two-pass mean and variance: values can be ~1e300 (penalties) next to ~1.
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  double squares = 0;
  for (double x : v) squares += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(squares / static_cast<double>(s.n - 1))
                 : std::numeric_limits<double>::quiet_NaN();
  return s;
}

TargetOutcome expected_running_time(double target,
                                    const std::vector<std::optional<std::int64_t>>& hits,
                                    const std::vector<std::int64_t>& used) {
  if (hits.size() != used.size()) throw std::invalid_argument("hits and used differ in size");
  TargetOutcome out;
  out.target = target;
  out.runs = hits.size();
  double total = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (hits[i]) {
      ++out.successes;
      total += static_cast<double>(*hits[i]);
    } else {
      total += static_cast<double>(used[i]);
    }
  }
  out.success_rate =
      out.runs ? static_cast<double>(out.successes) / static_cast<double>(out.runs) : 0;
  out.ert = out.successes ? total / static_cast<double>(out.successes)
                          : std::numeric_limits<double>::infinity();
  return out;
}

std::vector<double> average_ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;  // mean of ranks i+1 .. j+1
    for (std::size_t t = i; t <= j; ++t) ranks[order[t]] = rank;
    i = j + 1;
  }
  return ranks;
}

double mann_whitney_exact_cdf(std::size_t n1, std::size_t n2, double u) {
  // Under H0 every choice of which n1 of the N = n1 + n2 ranks belong to the
  // first sample is equally likely. count[m][s] = number of m-subsets of the
  // ranks seen so far whose rank sum minus m(m+1)/2 is s (that excess is U).
  // Adding rank r to an (m-1)-subset raises the excess by r - m.
  const std::size_t max_u = n1 * n2;
  std::vector<std::vector<long double>> count(n1 + 1, std::vector<long double>(max_u + 1, 0.0L));
  count[0][0] = 1.0L;
  const std::size_t total = n1 + n2;
  for (std::size_t r = 1; r <= total; ++r)
    for (std::size_t m = std::min(n1, r); m >= 1; --m) {
      const std::size_t step = r - m;  // excess added; <= n2 whenever the subset can complete
      if (step > n2) continue;
      for (std::size_t s = max_u; s + 1 > step; --s) {
        count[m][s] += count[m - 1][s - step];
        if (s == 0) break;
      }
    }
  long double all = 0, below = 0;
  for (std::size_t s = 0; s <= max_u; ++s) {
    all += count[n1][s];
    if (static_cast<double>(s) <= u + 1e-9) below += count[n1][s];
  }
  return static_cast<double>(below / all);
}

double a12_smaller_is_better(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) throw std::invalid_argument("A12 of an empty sample");
  double wins = 0;
  for (double a : x)
    for (double b : y) wins += a < b ? 1.0 : (a == b ? 0.5 : 0.0);
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

const char* a12_magnitude(double a12) {
  const double d = std::fabs(a12 - 0.5);
  if (d < 0.06) return "negligible";
  if (d < 0.14) return "small";
  if (d < 0.21) return "medium";
  return "large";
}

namespace {

// Sum of t^3 - t over the groups of equal values (t values each) of a sorted
// sample: the tie term of the rank tests' variance corrections.
double tie_term(const std::vector<double>& sorted) {
  double term = 0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i);
    term += t * t * t - t;
    i = j;
  }
  return term;
}

double two_sided_normal_p(double z) {
  const boost::math::normal standard;
  return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(standard, std::fabs(z))));
}

// Normal approximation with tie and continuity correction (Conover 1999,
// sec. 5.1): sets out.z and out.p.
void mann_whitney_normal(MannWhitney& out, double n1, double n2, double ties) {
  const double n = n1 + n2;
  const double mean_u = n1 * n2 / 2.0;
  const double variance = n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (variance <= 0) {  // every value equal: no evidence of a difference
    out.p = 1.0;
    return;
  }
  const double deviation = std::max(0.0, std::fabs(out.u - mean_u) - 0.5);
  out.z = std::copysign(deviation / std::sqrt(variance), out.u - mean_u);
  out.p = two_sided_normal_p(out.z);
}

}  // namespace

MannWhitney mann_whitney(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) throw std::invalid_argument("Mann-Whitney test of an empty sample");
  const std::size_t n1 = x.size(), n2 = y.size();
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  const std::vector<double> ranks = average_ranks(pooled);
  double r1 = 0;
  for (std::size_t i = 0; i < n1; ++i) r1 += ranks[i];
  MannWhitney out;
  const double dn1 = static_cast<double>(n1), dn2 = static_cast<double>(n2);
  out.u = r1 - dn1 * (dn1 + 1.0) / 2.0;
  out.a12 = 1.0 - out.u / (dn1 * dn2);  // U counts x > y; A12 here counts x < y
  std::sort(pooled.begin(), pooled.end());
  const double ties = tie_term(pooled);
  if (ties == 0 && n1 <= mann_whitney_exact_limit && n2 <= mann_whitney_exact_limit) {
    out.exact = true;
    const double smaller = std::min(out.u, dn1 * dn2 - out.u);
    out.p = std::min(1.0, 2.0 * mann_whitney_exact_cdf(n1, n2, smaller));
    return out;
  }
  mann_whitney_normal(out, dn1, dn2, ties);
  return out;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0;  // step-down: adjusted values never decrease along the order
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

namespace {

// Average ranks per treatment over the blocks; returns the tie term summed
// over all blocks.
double friedman_ranks(const std::vector<std::vector<double>>& table, Friedman& f) {
  const double N = static_cast<double>(f.blocks);
  f.average_ranks.assign(f.treatments, 0.0);
  double ties = 0;
  for (const auto& row : table) {
    if (row.size() != f.treatments) throw std::invalid_argument("Friedman table is ragged");
    const auto ranks = average_ranks(row);
    for (std::size_t j = 0; j < f.treatments; ++j) f.average_ranks[j] += ranks[j] / N;
    std::vector<double> sorted = row;
    std::sort(sorted.begin(), sorted.end());
    ties += tie_term(sorted);
  }
  return ties;
}

// Demšar (2006), eq. in sec. 3.2.2, then the tie correction; its p-value.
void friedman_chi_square(Friedman& f, double ties) {
  const double N = static_cast<double>(f.blocks), k = static_cast<double>(f.treatments);
  double sum_squares = 0;
  for (double r : f.average_ranks) sum_squares += r * r;
  f.chi_square_uncorrected =
      std::max(0.0, 12.0 * N / (k * (k + 1.0)) * (sum_squares - k * (k + 1.0) * (k + 1.0) / 4.0));
  f.tie_correction = 1.0 - ties / (N * k * (k * k - 1.0));
  // Every block all tied: no information, the statistic is 0.
  f.chi_square = f.tie_correction > 0 ? f.chi_square_uncorrected / f.tie_correction : 0.0;
  if (f.blocks <= 10)
    f.warning = "only " + std::to_string(f.blocks) +
                " problems: the chi-square and F approximations need more than 10 (Demšar 2006, "
                "sec. 3.2.2); read the p-values as indicative, not as a test";
  const boost::math::chi_squared chi(k - 1.0);
  f.chi_square_p = boost::math::cdf(boost::math::complement(chi, f.chi_square));
}

// Iman & Davenport's F form of the corrected chi-square and its p-value.
void iman_davenport(Friedman& f) {
  const double N = static_cast<double>(f.blocks), k = static_cast<double>(f.treatments);
  f.df1 = k - 1.0;
  f.df2 = (k - 1.0) * (N - 1.0);
  const double denominator = N * (k - 1.0) - f.chi_square;
  if (denominator <= 0) {  // perfect agreement of all blocks: F is infinite
    f.iman_davenport_f = std::numeric_limits<double>::infinity();
    f.iman_davenport_p = 0.0;
    return;
  }
  f.iman_davenport_f = (N - 1.0) * f.chi_square / denominator;
  const boost::math::fisher_f fisher(f.df1, f.df2);
  f.iman_davenport_p = boost::math::cdf(boost::math::complement(fisher, f.iman_davenport_f));
}

// z of each treatment against the best-ranked, two-sided p, Holm.
void posthoc_vs_best(Friedman& f) {
  const double N = static_cast<double>(f.blocks), k = static_cast<double>(f.treatments);
  f.best = static_cast<std::size_t>(
      std::min_element(f.average_ranks.begin(), f.average_ranks.end()) - f.average_ranks.begin());
  const double se = std::sqrt(k * (k + 1.0) / (6.0 * N));
  f.z.assign(f.treatments, 0.0);
  f.p.assign(f.treatments, 1.0);
  f.p_holm.assign(f.treatments, 1.0);
  std::vector<double> others_p;
  std::vector<std::size_t> others;
  for (std::size_t j = 0; j < f.treatments; ++j) {
    if (j == f.best) continue;
    f.z[j] = (f.average_ranks[j] - f.average_ranks[f.best]) / se;
    f.p[j] = two_sided_normal_p(f.z[j]);
    others.push_back(j);
    others_p.push_back(f.p[j]);
  }
  const auto adjusted = holm_adjust(others_p);
  for (std::size_t i = 0; i < others.size(); ++i) f.p_holm[others[i]] = adjusted[i];
}

}  // namespace

Friedman friedman(const std::vector<std::vector<double>>& table) {
  Friedman f;
  f.blocks = table.size();
  if (f.blocks < 2) throw std::invalid_argument("Friedman test needs at least 2 problems");
  f.treatments = table.front().size();
  if (f.treatments < 2) throw std::invalid_argument("Friedman test needs at least 2 optimisers");
  const double ties = friedman_ranks(table, f);
  friedman_chi_square(f, ties);
  iman_davenport(f);
  posthoc_vs_best(f);
  return f;
}

}  // namespace optbench::stats
