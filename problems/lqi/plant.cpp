#include "plant.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/json_input.hpp"
#include "../../core/json_reader.hpp"

namespace optbench::lqi {

namespace {

using nlohmann::json;

constexpr const char* format_name = "optbench-lqi-plant/1";
constexpr int max_samples = 10'000'000;
constexpr int max_states = 200;

std::vector<std::string> names(const JsonReader& value, bool allow_empty) {
  if (!value.value().is_array()) value.fail(" must be an array of names, got " + value.shown());
  if (!allow_empty && value.value().empty()) value.fail(" must not be empty");
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < value.value().size(); ++i) {
    std::string name = value[i].string();
    if (name.empty()) value[i].fail(": empty name");
    if (!seen.insert(name).second) value[i].fail(": duplicate name \"" + name + "\"");
    out.push_back(std::move(name));
  }
  return out;
}

int index_in(const JsonReader& where, const std::vector<std::string>& list, const std::string& name,
             const std::string& what) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& s : list) known += (known.empty() ? "" : ", ") + s;
  where.fail(": unknown " + what + " \"" + name + "\" (known: " + known + ")");
}

control::Matrix matrix(const JsonReader& value, int rows, int cols) {
  const auto shape = std::to_string(rows) + "x" + std::to_string(cols);
  if (!value.value().is_array() || static_cast<int>(value.value().size()) != rows)
    value.fail(": expected " + shape + " (an array of " + std::to_string(rows) + " rows), got " +
               value.shown());
  control::Matrix m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    const JsonReader row = value[static_cast<std::size_t>(i)];
    if (!row.value().is_array() || static_cast<int>(row.value().size()) != cols)
      row.fail(": expected a row of " + std::to_string(cols) + " numbers (" + shape + "), got " +
               row.shown());
    for (int j = 0; j < cols; ++j) m(i, j) = row[static_cast<std::size_t>(j)].finite_number();
  }
  return m;
}

// {"name": weight, ...} for diagonal weights outside the groups.
void fixed_weights(const JsonReader& value, const std::vector<std::string>& list,
                   const std::string& what, bool positive, control::Vector& out) {
  if (!value.value().is_object())
    value.fail(": expected an object {name: weight}, got " + value.shown());
  for (const auto& [key, entry] : value.members()) {
    const int i = index_in(entry, list, key, what);
    const double x = entry.finite_number();
    if (positive ? !(x > 0.0) : !(x >= 0.0))
      entry.fail(std::string(": weight must be ") + (positive ? "> 0" : ">= 0") + ", got " +
                 entry.shown());
    out(i) = x;
  }
}

}  // namespace

LqiPlant plant_from_json(const json& json_document, const std::string& origin) {
  const JsonReader document(json_document, origin, "plant");
  document.only_keys({"format", "name", "source", "notes", "states", "inputs", "outputs", "A", "B",
                      "C", "D", "tracked", "weights", "experiments", "fitness"});
  if (!document.has("format") || !document.at("format").value().is_string() ||
      document.at("format").value().get<std::string>() != format_name)
    document.fail(std::string(".format must be \"") + format_name + "\", got " +
                  (document.has("format") ? document.at("format").shown() : "nothing"));
  LqiPlant plant;
  if (const auto v = document.find("name")) plant.name = v->string();
  if (const auto v = document.find("source")) plant.source = v->string();
  if (const auto v = document.find("notes")) plant.notes = v->string();

  plant.states = names(document.at("states"), false);
  plant.inputs = names(document.at("inputs"), false);
  plant.outputs = names(document.at("outputs"), false);
  const int n = plant.n(), m = plant.m(), q = static_cast<int>(plant.outputs.size());
  if (n > max_states)
    document.at("states").fail(": at most " + std::to_string(max_states) + " states");
  plant.A = matrix(document.at("A"), n, n);
  plant.B = matrix(document.at("B"), n, m);
  plant.C = matrix(document.at("C"), q, n);
  plant.D = document.has("D") ? matrix(document.at("D"), q, m) : control::Matrix::Zero(q, m);

  const JsonReader tracked_in = document.at("tracked");
  const auto tracked = names(tracked_in, false);
  for (std::size_t i = 0; i < tracked.size(); ++i)
    plant.tracked.push_back(index_in(tracked_in[i], plant.outputs, tracked[i], "output"));
  if (plant.p() > m)
    tracked_in.fail(": " + std::to_string(plant.p()) + " tracked outputs but only " +
                    std::to_string(m) + " inputs: the integrators of LQI cannot all be controlled");
  plant.augmented_states = plant.states;
  for (const auto& t : tracked) {
    const std::string name = "int_" + t;
    for (const auto& s : plant.states)
      if (s == name)
        document.at("states").fail(": state name \"" + name +
                                   "\" clashes with the integrator of tracked output \"" + t +
                                   "\"");
    plant.augmented_states.push_back(name);
  }

  // Weights.
  const JsonReader weights = document.at("weights");
  if (!weights.value().is_object()) weights.fail(": expected an object, got " + weights.shown());
  weights.only_keys({"groups", "fixed_states", "fixed_inputs"});
  plant.fixed_state_weights = control::Vector::Zero(n + plant.p());
  plant.fixed_input_weights = control::Vector::Ones(m);
  if (const auto fixed = weights.find("fixed_states"))
    fixed_weights(*fixed, plant.augmented_states, "state", false, plant.fixed_state_weights);
  if (const auto fixed = weights.find("fixed_inputs"))
    fixed_weights(*fixed, plant.inputs, "input", true, plant.fixed_input_weights);
  const JsonReader groups = weights.at("groups");
  if (!groups.value().is_array() || groups.value().empty())
    groups.fail(": expected a non-empty array of groups, got " + groups.shown());
  std::vector<int> state_owner(static_cast<std::size_t>(n + plant.p()), -1);
  std::vector<int> input_owner(static_cast<std::size_t>(m), -1);
  std::set<std::string> group_names;
  for (std::size_t g = 0; g < groups.value().size(); ++g) {
    const JsonReader entry = groups[g];
    if (!entry.value().is_object()) entry.fail(": expected an object, got " + entry.shown());
    entry.only_keys({"name", "states", "inputs", "bounds"});
    WeightGroup group;
    group.name = entry.has("name") ? entry.at("name").string() : "z" + std::to_string(g + 1);
    if (!group_names.insert(group.name).second)
      entry.at("name").fail(": duplicate group name \"" + group.name + "\"");
    // The group's states or inputs (`key`), each in one group at most.
    const auto take = [&](const char* key, const std::vector<std::string>& known, const char* kind,
                          std::vector<int>& owners, std::vector<int>& members) {
      const auto given = entry.find(key);
      if (!given) return;
      const auto list = names(*given, true);
      for (std::size_t i = 0; i < list.size(); ++i) {
        const JsonReader item = (*given)[i];
        const int k = index_in(item, known, list[i], kind);
        auto& owner = owners[static_cast<std::size_t>(k)];
        if (owner >= 0)
          item.fail(": " + std::string(kind) + " \"" + list[i] + "\" is already in group " +
                    std::to_string(owner));
        owner = static_cast<int>(g);
        members.push_back(k);
      }
    };
    take("states", plant.augmented_states, "state", state_owner, group.states);
    take("inputs", plant.inputs, "input", input_owner, group.inputs);
    if (group.states.empty() && group.inputs.empty())
      entry.fail(": a group needs at least one state or input");
    if (const auto b = entry.find("bounds")) {
      if (!b->value().is_array() || b->value().size() != 2)
        b->fail(": expected [lower, upper] exponents, got " + b->shown());
      group.lower = (*b)[0].finite_number();
      group.upper = (*b)[1].finite_number();
      if (!(group.lower < group.upper)) b->fail(": lower must be below upper, got " + b->shown());
      if (group.lower < -300.0 || group.upper > 300.0)
        b->fail(": exponents must lie in [-300, 300], got " + b->shown());
    }
    plant.groups.push_back(std::move(group));
  }
  for (int s = 0; s < n + plant.p(); ++s)
    if (state_owner[static_cast<std::size_t>(s)] >= 0 && plant.fixed_state_weights(s) != 0.0)
      weights.at("fixed_states")
          .at(plant.augmented_states[static_cast<std::size_t>(s)])
          .fail(": state is also in a weight group");
  if (const auto fixed = weights.find("fixed_inputs"))
    for (const auto& [key, value] : fixed->members())
      for (int u = 0; u < m; ++u)
        if (plant.inputs[static_cast<std::size_t>(u)] == key &&
            input_owner[static_cast<std::size_t>(u)] >= 0)
          value.fail(": input is also in a weight group");

  // Experiments.
  const JsonReader experiments = document.at("experiments");
  if (!experiments.value().is_object())
    experiments.fail(": expected an object, got " + experiments.shown());
  experiments.only_keys({"steps", "duration", "sample_time"});
  const JsonReader steps = experiments.at("steps");
  if (!steps.value().is_array() || steps.value().empty())
    steps.fail(": expected a non-empty array of steps, got " + steps.shown());
  for (std::size_t i = 0; i < steps.value().size(); ++i) {
    const JsonReader entry = steps[i];
    if (!entry.value().is_object()) entry.fail(": expected an object, got " + entry.shown());
    entry.only_keys({"output", "amplitude"});
    StepExperiment step;
    const JsonReader output = entry.at("output");
    step.tracked = index_in(output, tracked, output.string(), "tracked output");
    if (const auto amplitude = entry.find("amplitude")) {
      step.amplitude = amplitude->finite_number();
      if (step.amplitude == 0.0) amplitude->fail(": must not be 0");
    }
    plant.steps.push_back(step);
  }
  if (const auto duration = experiments.find("duration")) {
    plant.duration = duration->finite_number();
    if (!(plant.duration > 0.0)) duration->fail(": must be > 0, got " + duration->shown());
  }
  if (const auto sample_time = experiments.find("sample_time")) {
    plant.sample_time = sample_time->finite_number();
    if (!(plant.sample_time > 0.0)) sample_time->fail(": must be > 0, got " + sample_time->shown());
  }
  const double ratio = plant.duration / plant.sample_time;
  const double whole = std::round(ratio);
  if (!(whole >= 1.0) || whole > max_samples || std::abs(ratio - whole) > 1e-9 * whole)
    experiments.fail(".duration: duration / sample_time = " + std::to_string(ratio) +
                     " must be a whole number of samples between 1 and " +
                     std::to_string(max_samples));
  plant.samples = static_cast<int>(whole);

  if (const auto fitness = document.find("fitness")) {
    if (!fitness->value().is_object())
      fitness->fail(": expected an object, got " + fitness->shown());
    fitness->only_keys({"itae", "effort", "effort_on"});
    if (const auto on = fitness->find("effort_on")) {
      if (!on->value().is_string() || (on->value() != "deviation" && on->value() != "input"))
        on->fail(": must be \"deviation\" or \"input\", got " + on->shown());
      plant.effort_on = on->value() == "input" ? EffortOn::input : EffortOn::deviation;
    }
    for (const char* key : {"itae", "effort"}) {
      const auto weight = fitness->find(key);
      if (!weight) continue;
      const double x = weight->finite_number();
      if (!(x >= 0.0)) weight->fail(": must be >= 0, got " + weight->shown());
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
      fixed_states[plant.augmented_states[static_cast<std::size_t>(s)]] =
          plant.fixed_state_weights(s);
  for (Eigen::Index u = 0; u < plant.fixed_input_weights.size(); ++u) {
    bool grouped = false;
    for (const auto& g : plant.groups)
      for (int i : g.inputs) grouped = grouped || i == u;
    if (!grouped)
      fixed_inputs[plant.inputs[static_cast<std::size_t>(u)]] = plant.fixed_input_weights(u);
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
  throw ConfigError(field + " = '" + shorten_for_message(text, 200) +
                    "': must be \"deviation\" or \"input\"");
}

const char* to_string(EffortOn e) { return e == EffortOn::input ? "input" : "deviation"; }

}  // namespace optbench::lqi
