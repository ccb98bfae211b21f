#pragma once
// The helicopter hover model of Ma, Wu & Ding 2017, eq. (1), as named data:
// 25 parameters (18 in A, 7 in B), with psi appended as an 11th state
// (psi_dot = r). See problems/helicopter/DEFINITION.md, section 1.
//
// States x = [u v w theta phi q p a_s b_s r psi], inputs [col lat lon ped].
#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace optbench::heli {

inline constexpr double gravity = 9.80665;  // m/s^2, standard gravity

// Indices into the 11-state plant vector and the 4-input vector.
enum State : int { u = 0, v, w, theta, phi, q, p, a_s, b_s, r, psi, state_count };
enum Input : int { col = 0, lat, lon, ped, input_count };

// Parameter names in the order of the table in DEFINITION.md section 1 (and of `values`).
inline constexpr std::array<std::string_view, 25> parameter_names = {
    "X_u",   "Y_v",   "Z_w",   "Z_a",   "Z_b",   "Z_r",   "M_u",  "M_v", "M_a",
    "L_u",   "L_v",   "L_b",   "tau",   "A_b",   "B_a",   "N_v",  "N_p", "N_r",
    "Z_col", "A_lat", "A_lon", "B_lat", "B_lon", "N_col", "N_ped"};

struct Model {
  std::string name;
  std::string source;
  std::string notes;
  std::array<double, 25> values{};  // in parameter_names order, SI units

  [[nodiscard]] double get(std::string_view parameter) const;  // throws ConfigError if unknown
  void set(std::string_view parameter, double value);

  using StateMatrix = Eigen::Matrix<double, state_count, state_count>;
  using InputMatrix = Eigen::Matrix<double, state_count, input_count>;
  [[nodiscard]] StateMatrix a_matrix() const;  // 11 x 11
  [[nodiscard]] InputMatrix b_matrix() const;  // 11 x 4
};

// SI unit of each parameter, for the model file.
std::string_view parameter_unit(std::string_view parameter);

// The default model (DEFINITION.md section 1): Mettler, Tischler & Kanade 2002, Yamaha R-50 hover.
Model mettler_r50();

// Model file (JSON), format "optbench-helicopter-model/1":
//   {"format": "optbench-helicopter-model/1", "name": ..., "source": ...,
//    "notes": ..., "parameters": {"X_u": {"value": -0.05046, "unit": "1/s"}, ...}}
// A parameter may also be given as a bare number. Missing, unknown, non-numeric
// and non-finite parameters are rejected with a ConfigError naming them.
Model model_from_json(const nlohmann::json& document, const std::string& origin);
nlohmann::json model_to_json(const Model& model);
Model load_model_file(const std::string& path);
// The model of `path`, or the default model (mettler_r50) when `path` is empty:
// the one rule every front-end and study uses for an optional model file.
Model load_model_or_default(const std::string& path);
void save_model_file(const Model& model, const std::string& path);

}  // namespace optbench::heli
