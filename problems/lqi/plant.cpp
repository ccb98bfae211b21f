#include "optbench/problems/lqi/plant.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "optbench/core/errors.hpp"
#include "optbench/core/json_input.hpp"

namespace optbench::lqi {

namespace {

using nlohmann::json;

constexpr const char* format_name = "optbench-lqi-plant/1";
constexpr int max_samples = 10'000'000;
constexpr int max_states = 200;

// Error helper: every message is "<origin>: <json path>: <what>".
struct Where {
  const std::string& origin;
  // Keys and names in `path` and `what` come from the file: both are cut
  // short (a 50 MB key is quoted by its first characters and its size).
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw ConfigError(origin + ": " + shorten_for_message(path, 200) + ": " +
                      shorten_for_message(what, 300));
  }
};

std::string shown(const json& value) {
  std::string s = value.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

void only_keys(const Where& w, const json& object, const std::string& path,
               std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string known;
      for (const char* a : allowed) known += (known.empty() ? "" : ", ") + std::string(a);
      w.fail(path + "/" + key, "unknown key (known: " + known + ")");
    }
  }
}

const json& member(const Where& w, const json& object, const std::string& path, const char* key) {
  if (!object.contains(key)) w.fail(path + "/" + key, "missing");
  return object.at(key);
}

double finite_number(const Where& w, const json& value, const std::string& path) {
  if (!value.is_number()) w.fail(path, "expected a number, got " + shown(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) w.fail(path, "must be finite, got " + shown(value));
  return x;
}

std::string text(const Where& w, const json& value, const std::string& path) {
  if (!value.is_string()) w.fail(path, "expected a string, got " + shown(value));
  return value.get<std::string>();
}

std::vector<std::string> names(const Where& w, const json& value, const std::string& path,
                               bool allow_empty) {
  if (!value.is_array()) w.fail(path, "expected an array of names, got " + shown(value));
  if (!allow_empty && value.empty()) w.fail(path, "must not be empty");
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item_path = path + "/" + std::to_string(i);
    std::string name = text(w, value[i], item_path);
    if (name.empty()) w.fail(item_path, "empty name");
    if (!seen.insert(name).second) w.fail(item_path, "duplicate name \"" + name + "\"");
    out.push_back(std::move(name));
  }
  return out;
}

int index_in(const Where& w, const std::vector<std::string>& list, const std::string& name,
             const std::string& path, const std::string& what) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& s : list) known += (known.empty() ? "" : ", ") + s;
  w.fail(path, "unknown " + what + " \"" + name + "\" (known: " + known + ")");
}

control::Matrix matrix(const Where& w, const json& value, const std::string& path, int rows,
                       int cols) {
  const auto shape = std::to_string(rows) + "x" + std::to_string(cols);
  if (!value.is_array() || static_cast<int>(value.size()) != rows)
    w.fail(path, "expected " + shape + " (an array of " + std::to_string(rows) + " rows), got " +
                     shown(value));
  control::Matrix m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    const auto row_path = path + "/" + std::to_string(i);
    const json& row = value[static_cast<std::size_t>(i)];
    if (!row.is_array() || static_cast<int>(row.size()) != cols)
      w.fail(row_path, "expected a row of " + std::to_string(cols) + " numbers (" + shape +
                           "), got " + shown(row));
    for (int j = 0; j < cols; ++j)
      m(i, j) = finite_number(w, row[static_cast<std::size_t>(j)], row_path + "/" + std::to_string(j));
  }
  return m;
}

// {"name": weight, ...} for diagonal weights outside the groups.
void fixed_weights(const Where& w, const json& value, const std::string& path,
                   const std::vector<std::string>& list, const std::string& what, bool positive,
                   control::Vector& out) {
  if (!value.is_object()) w.fail(path, "expected an object {name: weight}, got " + shown(value));
  for (const auto& [key, entry] : value.items()) {
    const auto entry_path = path + "/" + key;
    const int i = index_in(w, list, key, entry_path, what);
    const double x = finite_number(w, entry, entry_path);
    if (positive ? !(x > 0.0) : !(x >= 0.0))
      w.fail(entry_path, std::string("weight must be ") + (positive ? "> 0" : ">= 0") + ", got " +
                             shown(entry));
    out(i) = x;
  }
}

}  // namespace

LqiPlant plant_from_json(const json& document, const std::string& origin) {
  const Where w{origin};
  if (!document.is_object()) w.fail("/", "a plant file must be a JSON object");
  only_keys(w, document, "", {"format", "name", "source", "notes", "states", "inputs", "outputs",
                               "A", "B", "C", "D", "tracked", "weights", "experiments",
                               "fitness"});
  if (!document.contains("format") || !document.at("format").is_string() ||
      document.at("format").get<std::string>() != format_name)
    w.fail("/format", std::string("must be \"") + format_name + "\", got " +
                          (document.contains("format") ? shown(document.at("format")) : "nothing"));
  LqiPlant plant;
  if (document.contains("name")) plant.name = text(w, document.at("name"), "/name");
  if (document.contains("source")) plant.source = text(w, document.at("source"), "/source");
  if (document.contains("notes")) plant.notes = text(w, document.at("notes"), "/notes");

  plant.states = names(w, member(w, document, "", "states"), "/states", false);
  plant.inputs = names(w, member(w, document, "", "inputs"), "/inputs", false);
  plant.outputs = names(w, member(w, document, "", "outputs"), "/outputs", false);
  const int n = plant.n(), m = plant.m(), q = static_cast<int>(plant.outputs.size());
  if (n > max_states) w.fail("/states", "at most " + std::to_string(max_states) + " states");
  plant.A = matrix(w, member(w, document, "", "A"), "/A", n, n);
  plant.B = matrix(w, member(w, document, "", "B"), "/B", n, m);
  plant.C = matrix(w, member(w, document, "", "C"), "/C", q, n);
  plant.D = document.contains("D") ? matrix(w, document.at("D"), "/D", q, m)
                                   : control::Matrix::Zero(q, m);

  const auto tracked = names(w, member(w, document, "", "tracked"), "/tracked", false);
  for (std::size_t i = 0; i < tracked.size(); ++i)
    plant.tracked.push_back(
        index_in(w, plant.outputs, tracked[i], "/tracked/" + std::to_string(i), "output"));
  if (plant.p() > m)
    w.fail("/tracked", std::to_string(plant.p()) + " tracked outputs but only " +
                           std::to_string(m) +
                           " inputs: the integrators of LQI cannot all be controlled");
  plant.augmented_states = plant.states;
  for (const auto& t : tracked) {
    const std::string name = "int_" + t;
    for (const auto& s : plant.states)
      if (s == name)
        w.fail("/states", "state name \"" + name + "\" clashes with the integrator of tracked "
                          "output \"" + t + "\"");
    plant.augmented_states.push_back(name);
  }

  // Weights.
  const json& weights = member(w, document, "", "weights");
  if (!weights.is_object()) w.fail("/weights", "expected an object, got " + shown(weights));
  only_keys(w, weights, "/weights", {"groups", "fixed_states", "fixed_inputs"});
  plant.fixed_state_weights = control::Vector::Zero(n + plant.p());
  plant.fixed_input_weights = control::Vector::Ones(m);
  if (weights.contains("fixed_states"))
    fixed_weights(w, weights.at("fixed_states"), "/weights/fixed_states", plant.augmented_states,
                  "state", false, plant.fixed_state_weights);
  if (weights.contains("fixed_inputs"))
    fixed_weights(w, weights.at("fixed_inputs"), "/weights/fixed_inputs", plant.inputs, "input",
                  true, plant.fixed_input_weights);
  const json& groups = member(w, weights, "/weights", "groups");
  if (!groups.is_array() || groups.empty())
    w.fail("/weights/groups", "expected a non-empty array of groups, got " + shown(groups));
  std::vector<int> state_owner(static_cast<std::size_t>(n + plant.p()), -1);
  std::vector<int> input_owner(static_cast<std::size_t>(m), -1);
  std::set<std::string> group_names;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::string path = "/weights/groups/" + std::to_string(g);
    const json& entry = groups[g];
    if (!entry.is_object()) w.fail(path, "expected an object, got " + shown(entry));
    only_keys(w, entry, path, {"name", "states", "inputs", "bounds"});
    WeightGroup group;
    group.name = entry.contains("name") ? text(w, entry.at("name"), path + "/name")
                                        : "z" + std::to_string(g + 1);
    if (!group_names.insert(group.name).second)
      w.fail(path + "/name", "duplicate group name \"" + group.name + "\"");
    // The group's states or inputs (`key`), each in one group at most.
    const auto take = [&](const char* key, const std::vector<std::string>& known, const char* kind,
                          std::vector<int>& owners, std::vector<int>& members) {
      if (!entry.contains(key)) return;
      const std::string list_path = path + "/" + key;
      const auto list = names(w, entry.at(key), list_path, true);
      for (std::size_t i = 0; i < list.size(); ++i) {
        const auto item = list_path + "/" + std::to_string(i);
        const int k = index_in(w, known, list[i], item, kind);
        auto& owner = owners[static_cast<std::size_t>(k)];
        if (owner >= 0)
          w.fail(item, std::string(kind) + " \"" + list[i] + "\" is already in group " +
                           std::to_string(owner));
        owner = static_cast<int>(g);
        members.push_back(k);
      }
    };
    take("states", plant.augmented_states, "state", state_owner, group.states);
    take("inputs", plant.inputs, "input", input_owner, group.inputs);
    if (group.states.empty() && group.inputs.empty())
      w.fail(path, "a group needs at least one state or input");
    if (entry.contains("bounds")) {
      const json& b = entry.at("bounds");
      if (!b.is_array() || b.size() != 2)
        w.fail(path + "/bounds", "expected [lower, upper] exponents, got " + shown(b));
      group.lower = finite_number(w, b[0], path + "/bounds/0");
      group.upper = finite_number(w, b[1], path + "/bounds/1");
      if (!(group.lower < group.upper))
        w.fail(path + "/bounds", "lower must be below upper, got " + shown(b));
      if (group.lower < -300.0 || group.upper > 300.0)
        w.fail(path + "/bounds", "exponents must lie in [-300, 300], got " + shown(b));
    }
    plant.groups.push_back(std::move(group));
  }
  for (int s = 0; s < n + plant.p(); ++s)
    if (state_owner[static_cast<std::size_t>(s)] >= 0 && plant.fixed_state_weights(s) != 0.0)
      w.fail("/weights/fixed_states/" + plant.augmented_states[static_cast<std::size_t>(s)],
             "state is also in a weight group");
  if (weights.contains("fixed_inputs"))
    for (const auto& [key, value] : weights.at("fixed_inputs").items())
      for (int u = 0; u < m; ++u)
        if (plant.inputs[static_cast<std::size_t>(u)] == key &&
            input_owner[static_cast<std::size_t>(u)] >= 0)
          w.fail("/weights/fixed_inputs/" + key, "input is also in a weight group");

  // Experiments.
  const json& experiments = member(w, document, "", "experiments");
  if (!experiments.is_object())
    w.fail("/experiments", "expected an object, got " + shown(experiments));
  only_keys(w, experiments, "/experiments", {"steps", "duration", "sample_time"});
  const json& steps = member(w, experiments, "/experiments", "steps");
  if (!steps.is_array() || steps.empty())
    w.fail("/experiments/steps", "expected a non-empty array of steps, got " + shown(steps));
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string path = "/experiments/steps/" + std::to_string(i);
    const json& entry = steps[i];
    if (!entry.is_object()) w.fail(path, "expected an object, got " + shown(entry));
    only_keys(w, entry, path, {"output", "amplitude"});
    StepExperiment step;
    const std::string output = text(w, member(w, entry, path, "output"), path + "/output");
    step.tracked = index_in(w, tracked, output, path + "/output", "tracked output");
    if (entry.contains("amplitude")) {
      step.amplitude = finite_number(w, entry.at("amplitude"), path + "/amplitude");
      if (step.amplitude == 0.0) w.fail(path + "/amplitude", "must not be 0");
    }
    plant.steps.push_back(step);
  }
  if (experiments.contains("duration")) {
    plant.duration = finite_number(w, experiments.at("duration"), "/experiments/duration");
    if (!(plant.duration > 0.0))
      w.fail("/experiments/duration", "must be > 0, got " + shown(experiments.at("duration")));
  }
  if (experiments.contains("sample_time")) {
    plant.sample_time =
        finite_number(w, experiments.at("sample_time"), "/experiments/sample_time");
    if (!(plant.sample_time > 0.0))
      w.fail("/experiments/sample_time",
             "must be > 0, got " + shown(experiments.at("sample_time")));
  }
  const double ratio = plant.duration / plant.sample_time;
  const double whole = std::round(ratio);
  if (!(whole >= 1.0) || whole > max_samples || std::abs(ratio - whole) > 1e-9 * whole)
    w.fail("/experiments/duration",
           "duration / sample_time = " + std::to_string(ratio) +
               " must be a whole number of samples between 1 and " + std::to_string(max_samples));
  plant.samples = static_cast<int>(whole);

  if (document.contains("fitness")) {
    const json& fitness = document.at("fitness");
    if (!fitness.is_object()) w.fail("/fitness", "expected an object, got " + shown(fitness));
    only_keys(w, fitness, "/fitness", {"itae", "effort", "effort_on"});
    if (fitness.contains("effort_on")) {
      const json& on = fitness.at("effort_on");
      if (!on.is_string() || (on != "deviation" && on != "input"))
        w.fail("/fitness/effort_on", "must be \"deviation\" or \"input\", got " + shown(on));
      plant.effort_on = on == "input" ? EffortOn::input : EffortOn::deviation;
    }
    for (const char* key : {"itae", "effort"}) {
      if (!fitness.contains(key)) continue;
      const std::string path = std::string("/fitness/") + key;
      const double x = finite_number(w, fitness.at(key), path);
      if (!(x >= 0.0)) w.fail(path, "must be >= 0, got " + shown(fitness.at(key)));
      (key == std::string("itae") ? plant.itae_weight : plant.effort_weight) = x;
    }
  }
  return plant;
}

LqiPlant load_plant_file(const std::string& path) {
  // Within the limits of every outside JSON (core/json_input.hpp): nesting
  // depth, size (a plant file is a few kB; /dev/zero is an error, not an
  // endless read) and duplicate keys.
  const std::string field = "plant file '" + shorten_for_message(path, 200) + "'";
  const json document = parse_json_text(field, read_text_file(field, path));
  return plant_from_json(document, field);
}

json plant_to_json(const LqiPlant& plant) {
  const auto rows = [](const control::Matrix& m) {
    json out = json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      json row = json::array();
      for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
      out.push_back(row);
    }
    return out;
  };
  json tracked = json::array();
  for (int t : plant.tracked) tracked.push_back(plant.outputs[static_cast<std::size_t>(t)]);
  json groups = json::array();
  for (const auto& g : plant.groups) {
    json states = json::array(), inputs = json::array();
    for (int s : g.states) states.push_back(plant.augmented_states[static_cast<std::size_t>(s)]);
    for (int u : g.inputs) inputs.push_back(plant.inputs[static_cast<std::size_t>(u)]);
    json entry = {{"name", g.name}, {"bounds", {g.lower, g.upper}}};
    if (!states.empty()) entry["states"] = states;
    if (!inputs.empty()) entry["inputs"] = inputs;
    groups.push_back(entry);
  }
  json fixed_states = json::object(), fixed_inputs = json::object();
  for (Eigen::Index s = 0; s < plant.fixed_state_weights.size(); ++s)
    if (plant.fixed_state_weights(s) != 0.0)
      fixed_states[plant.augmented_states[static_cast<std::size_t>(s)]] = plant.fixed_state_weights(s);
  for (Eigen::Index u = 0; u < plant.fixed_input_weights.size(); ++u) {
    bool grouped = false;
    for (const auto& g : plant.groups)
      for (int i : g.inputs) grouped = grouped || i == u;
    if (!grouped) fixed_inputs[plant.inputs[static_cast<std::size_t>(u)]] = plant.fixed_input_weights(u);
  }
  json steps = json::array();
  for (const auto& s : plant.steps)
    steps.push_back({{"output", plant.outputs[static_cast<std::size_t>(
                                    plant.tracked[static_cast<std::size_t>(s.tracked)])]},
                     {"amplitude", s.amplitude}});
  return {{"format", format_name},
          {"name", plant.name},
          {"source", plant.source},
          {"notes", plant.notes},
          {"states", plant.states},
          {"inputs", plant.inputs},
          {"outputs", plant.outputs},
          {"A", rows(plant.A)},
          {"B", rows(plant.B)},
          {"C", rows(plant.C)},
          {"D", rows(plant.D)},
          {"tracked", tracked},
          {"weights",
           {{"groups", groups}, {"fixed_states", fixed_states}, {"fixed_inputs", fixed_inputs}}},
          {"experiments",
           {{"steps", steps}, {"duration", plant.duration}, {"sample_time", plant.sample_time}}},
          {"fitness",
           {{"itae", plant.itae_weight},
            {"effort", plant.effort_weight},
            {"effort_on", to_string(plant.effort_on)}}}};
}

EffortOn effort_on_from_text(const std::string& field, const std::string& text) {
  if (text == "deviation") return EffortOn::deviation;
  if (text == "input") return EffortOn::input;
  throw ConfigError(field + " = '" + shorten_for_message(text, 200) + "': must be \"deviation\" or \"input\"");
}

const char* to_string(EffortOn e) { return e == EffortOn::input ? "input" : "deviation"; }

}  // namespace optbench::lqi
