#pragma once
// A user's linear plant for LQI tuning, read from an `optbench-lqi-plant/1`
// JSON file (format in README.md): the plant xdot = A x + B u, y = C x + D u
// with named states, inputs and outputs; the tracked outputs (one integrator
// each); which diagonal entries of the LQI weights share a search exponent and
// the exponent box; the step experiments and the fitness weights. Every field
// is validated; a bad one is a ConfigError naming the file and its JSON path.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "../../control/control.hpp"

namespace optbench::lqi {

// One search exponent z: every member gets the diagonal weight 10^z
// (states of the augmented system [x; x_i] in Q, inputs in R).
struct WeightGroup {
  std::string name;
  std::vector<int> states;  // indices into the augmented state [x (n); x_i (p)]
  std::vector<int> inputs;  // indices into u
  double lower = -2.0;      // exponent box
  double upper = 4.0;
};

// A step of one tracked output's reference from rest at the origin.
struct StepExperiment {
  int tracked = 0;         // index into LqiPlant::tracked
  double amplitude = 1.0;  // reference value after the step
};

// The effort term's signal (fitness.effort_on of the file: "deviation" or
// "input").
enum class EffortOn { deviation, input };
// "deviation" / "input"; ConfigError naming `field` and the text otherwise.
EffortOn effort_on_from_text(const std::string& field, const std::string& text);
const char* to_string(EffortOn e);

struct LqiPlant {
  std::string name, source, notes;
  std::vector<std::string> states, inputs, outputs;
  control::Matrix A, B, C, D;  // n x n, n x m, q x n, q x m
  std::vector<int> tracked;    // indices into outputs (p of them, p <= m)
  // Augmented state names: the states, then "int_<output>" per tracked output.
  std::vector<std::string> augmented_states;
  std::vector<WeightGroup> groups;
  control::Vector fixed_state_weights;  // n + p; diagonal of Q outside the groups (default 0)
  control::Vector fixed_input_weights;  // m; diagonal of R outside the groups (default 1)
  std::vector<StepExperiment> steps;
  double duration = 20.0;     // seconds per experiment
  double sample_time = 0.01;  // ZOH sample time dt; samples k = 1..N, N = duration / dt
  int samples = 2000;
  double itae_weight = 1.0;    // l1
  double effort_weight = 1.0;  // l2
  // What the effort term charges: the deviation u - u_ss from the steady
  // input that holds the reference (default), or the input u itself.
  EffortOn effort_on = EffortOn::deviation;

  [[nodiscard]] int n() const { return static_cast<int>(states.size()); }
  [[nodiscard]] int m() const { return static_cast<int>(inputs.size()); }
  [[nodiscard]] int p() const { return static_cast<int>(tracked.size()); }
  [[nodiscard]] int dimension() const { return static_cast<int>(groups.size()); }
};

// `origin` prefixes every error message (e.g. "plant file 'x.json'").
LqiPlant plant_from_json(const nlohmann::json& document, const std::string& origin);
LqiPlant load_plant_file(const std::string& path);
nlohmann::json plant_to_json(const LqiPlant& plant);

}  // namespace optbench::lqi
