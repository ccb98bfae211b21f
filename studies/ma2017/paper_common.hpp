#pragma once
// Shared pieces of `optbench-ma2017 robustness` and `optbench-ma2017 paper`:
// argument checks and JSON/CSV writers for the robustness results.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "robustness.hpp"

namespace optbench::cli::paper {

// rho of the LQG/LTR inner controller unless told otherwise; chosen from the
// recovery sweep of Fig. 10 (results/paper/README.md says why).
inline constexpr double default_rho = 1e6;

std::array<double, 8> decision_vector(const std::string& field, const std::vector<double>& z);
// The 8 exponents from command-line words: "3 3 3 0 0 0 0 0" (8 words) or
// "3,3,3,0,0,0,0,0" (one), or a mix; decimal numbers only, as every --x
// (parse_number_list: "0x3", "inf", "1,,2" are ConfigErrors naming the field).
std::array<double, 8> decision_vector(const std::string& field,
                                      const std::vector<std::string>& words);
void check_rho(double rho);

// Per loop (target, lqg) and channel (lat, lon, ped).
nlohmann::json margins_json(const heli::Design& design);
nlohmann::json monte_carlo_json(const heli::MonteCarloResult& result);
void write_monte_carlo_csv(const std::string& path, const heli::MonteCarloResult& result);

}  // namespace optbench::cli::paper
