#include "harness/suite.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "optimizers/registry.hpp"
#include "problems/registry.hpp"

namespace optbench {

namespace {

using nlohmann::json;

std::string type_name(const json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return "integer";
  if (v.is_number_float()) return "number";
  return v.type_name();
}

void check_keys(const json& object, const std::string& path,
                std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : object.items()) {
    (void)value;
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string names;
      for (const char* a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
      throw ConfigError(path + ": unknown key '" + key + "' (allowed: " + names + ")");
    }
  }
}

const json& require(const json& object, const std::string& path, const char* key) {
  if (!object.contains(key)) throw ConfigError(path + "." + key + " is required but missing");
  return object.at(key);
}

const json& require_object(const json& v, const std::string& path) {
  if (!v.is_object())
    throw ConfigError(path + " must be an object, got " + type_name(v) + " " + v.dump());
  return v;
}

std::string require_string(const json& v, const std::string& path) {
  if (!v.is_string())
    throw ConfigError(path + " must be a string, got " + type_name(v) + " " + v.dump());
  return v.get<std::string>();
}

// Integers must be written as JSON integers (30, not 30.0 or "30").
std::int64_t require_integer(const json& v, const std::string& path, std::int64_t lo,
                             std::int64_t hi) {
  if (!v.is_number_integer() && !v.is_number_unsigned())
    throw ConfigError(path + " must be an integer, got " + type_name(v) + " " + v.dump());
  if (v.is_number_unsigned() && v.get<std::uint64_t>() >
                                    static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throw ConfigError(path + " = " + v.dump() + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  const auto value = v.get<std::int64_t>();
  if (value < lo || value > hi)
    throw ConfigError(path + " = " + v.dump() + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  return value;
}

// Labels name folders and CSV rows, so they are restricted to a portable,
// quote-free alphabet.
std::string require_label(const json& v, const std::string& path) {
  std::string label = require_string(v, path);
  const bool ok = !label.empty() && label.size() <= 64 &&
                  std::isalnum(static_cast<unsigned char>(label.front())) &&
                  std::all_of(label.begin(), label.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                           c == '.' || c == '+';
                  });
  if (!ok)
    throw ConfigError(path + " = '" + label +
                      "' is not a valid label (1-64 characters from A-Z a-z 0-9 - _ . +, "
                      "starting with a letter or digit)");
  return label;
}

std::vector<double> parse_targets(const json& v, const std::string& path) {
  if (!v.is_array()) throw ConfigError(path + " must be an array of numbers, got " + v.dump());
  std::vector<double> targets;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    if (!v[i].is_number()) throw ConfigError(item + " must be a number, got " + v[i].dump());
    const double t = v[i].get<double>();
    if (!std::isfinite(t)) throw ConfigError(item + " must be finite, got " + v[i].dump());
    targets.push_back(t);
  }
  // Easiest (largest) target first, as in COCO's target lists.
  std::sort(targets.begin(), targets.end(), std::greater<>());
  if (std::adjacent_find(targets.begin(), targets.end()) != targets.end())
    throw ConfigError(path + " contains a repeated value");
  return targets;
}

// Constructs the object once so its factory validates everything the
// declared specs cannot (e.g. an odd ABC colony, an unreadable model file).
template <class T>
void validate_entry(const Registry<T>& registry, const std::string& name, const json& given,
                    const std::string& name_path, const std::string& params_path) {
  const RegistryEntry<T>* entry = nullptr;
  try {
    entry = &registry.find(name);
  } catch (const ConfigError& e) {
    throw ConfigError(name_path + ": " + e.what());
  }
  // The declared specs first: their messages then carry the full field path.
  Parameters::parse(params_path, entry->parameters, given);
  try {
    (void)entry->make(given);
  } catch (const std::exception& e) {
    throw ConfigError(params_path + ": " + e.what());
  }
}

}  // namespace

Suite parse_suite(const json& document) {
  const std::string root = "suite";
  require_object(document, root);
  check_keys(document, root,
             {"name", "description", "master_seed", "runs", "budget", "max_evaluation_seconds",
              "targets", "problems", "optimizers"});
  Suite suite;
  suite.name = require_label(require(document, root, "name"), root + ".name");
  if (document.contains("description"))
    suite.description = require_string(document.at("description"), root + ".description");
  {
    const json& seed = require(document, root, "master_seed");
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
      throw ConfigError(root + ".master_seed must be a non-negative integer, got " +
                        type_name(seed) + " " + seed.dump());
    suite.master_seed = seed.get<std::uint64_t>();
  }
  suite.runs = static_cast<int>(
      require_integer(require(document, root, "runs"), root + ".runs", 1, 100000));

  const std::string budget_path = root + ".budget";
  const json& budget = require_object(require(document, root, "budget"), budget_path);
  check_keys(budget, budget_path, {"evaluations", "iterations"});
  suite.termination.max_evaluations = require_integer(
      require(budget, budget_path, "evaluations"), budget_path + ".evaluations", 1,
      std::int64_t{1} << 40);
  if (budget.contains("iterations") && !budget.at("iterations").is_null())
    suite.termination.max_iterations = require_integer(
        budget.at("iterations"), budget_path + ".iterations", 1, std::int64_t{1} << 40);

  if (document.contains("max_evaluation_seconds")) {
    const std::string path = root + ".max_evaluation_seconds";
    const json& limit = document.at("max_evaluation_seconds");
    if (!limit.is_number())
      throw ConfigError(path + " must be a number of seconds, got " + type_name(limit) + " " +
                        limit.dump());
    const double seconds = limit.get<double>();
    // JSON has no NaN or infinity literal, but an overflowing literal is
    // rejected by the parser and a huge one is still finite: check anyway.
    if (!std::isfinite(seconds) || !(seconds > 0.0))
      throw ConfigError(path + " = " + limit.dump() + " must be finite and > 0 (seconds)");
    suite.max_evaluation_seconds = seconds;
  }

  std::vector<double> default_targets;
  if (document.contains("targets"))
    default_targets = parse_targets(document.at("targets"), root + ".targets");

  const std::string problems_path = root + ".problems";
  const json& problems = require(document, root, "problems");
  if (!problems.is_array() || problems.empty())
    throw ConfigError(problems_path + " must be a non-empty array, got " + problems.dump());
  std::set<std::string> problem_labels;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const std::string path = problems_path + "[" + std::to_string(i) + "]";
    const json& p = require_object(problems[i], path);
    check_keys(p, path, {"label", "name", "options", "targets"});
    SuiteProblem sp;
    sp.name = require_string(require(p, path, "name"), path + ".name");
    sp.label = p.contains("label") ? require_label(p.at("label"), path + ".label")
                                   : require_label(p.at("name"), path + ".name");
    if (!problem_labels.insert(sp.label).second)
      throw ConfigError(path + ".label = '" + sp.label +
                        "' is used twice; give each problem instance its own label");
    const json options = p.contains("options") ? p.at("options") : json::object();
    require_object(options, path + ".options");
    validate_entry(problem_registry(), sp.name, options, path + ".name", path + ".options");
    sp.options_json = options.dump();
    sp.targets =
        p.contains("targets") ? parse_targets(p.at("targets"), path + ".targets") : default_targets;
    suite.problems.push_back(std::move(sp));
  }

  const std::string optimizers_path = root + ".optimizers";
  const json& optimizers = require(document, root, "optimizers");
  if (!optimizers.is_array() || optimizers.empty())
    throw ConfigError(optimizers_path + " must be a non-empty array, got " + optimizers.dump());
  std::set<std::string> optimizer_labels;
  for (std::size_t i = 0; i < optimizers.size(); ++i) {
    const std::string path = optimizers_path + "[" + std::to_string(i) + "]";
    const json& o = require_object(optimizers[i], path);
    check_keys(o, path, {"label", "name", "parameters"});
    SuiteOptimizer so;
    so.name = require_string(require(o, path, "name"), path + ".name");
    so.label = o.contains("label") ? require_label(o.at("label"), path + ".label")
                                   : require_label(o.at("name"), path + ".name");
    if (!optimizer_labels.insert(so.label).second)
      throw ConfigError(path + ".label = '" + so.label +
                        "' is used twice; give each optimiser configuration its own label");
    const json parameters = o.contains("parameters") ? o.at("parameters") : json::object();
    require_object(parameters, path + ".parameters");
    validate_entry(optimizer_registry(), so.name, parameters, path + ".name",
                   path + ".parameters");
    so.parameters_json = parameters.dump();
    suite.optimizers.push_back(std::move(so));
  }
  return suite;
}

Suite load_suite_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("suite file '" + path.string() + "' cannot be opened");
  std::stringstream buffer;
  buffer << in.rdbuf();
  json document;
  try {
    document = json::parse(buffer.str());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw ConfigError("suite file '" + path.string() + "' is not valid JSON: " + e.what());
  }
  try {
    return parse_suite(document);
  } catch (const ConfigError& e) {
    throw ConfigError("suite file '" + path.string() + "': " + e.what());
  }
}

json suite_to_json(const Suite& suite) {
  json problems = json::array();
  for (const auto& p : suite.problems)
    problems.push_back({{"label", p.label},
                        {"name", p.name},
                        {"options", json::parse(p.options_json)},
                        {"targets", p.targets}});
  json optimizers = json::array();
  for (const auto& o : suite.optimizers)
    optimizers.push_back(
        {{"label", o.label}, {"name", o.name}, {"parameters", json::parse(o.parameters_json)}});
  json budget{{"evaluations", suite.termination.max_evaluations}};
  if (suite.termination.max_iterations) budget["iterations"] = *suite.termination.max_iterations;
  json canonical{{"name", suite.name},         {"description", suite.description},
                 {"master_seed", suite.master_seed}, {"runs", suite.runs},
                 {"budget", budget},           {"problems", problems},
                 {"optimizers", optimizers}};
  // Only when set, so results directories written before the field existed
  // still match their suite on --resume.
  if (suite.max_evaluation_seconds > 0.0)
    canonical["max_evaluation_seconds"] = suite.max_evaluation_seconds;
  return canonical;
}

std::uint64_t derive_run_seed(std::uint64_t master_seed, const std::string& problem_label,
                              const std::string& optimizer_label, int run) {
  // FNV-1a, 64-bit (Fowler, Noll & Vo; offset basis and prime from the
  // IETF draft-eastlake-fnv): order-sensitive and cheap; the separator byte
  // cannot occur in a label, so distinct identities hash distinct strings.
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  const auto feed = [&hash](const std::string& text) {
    for (unsigned char c : text) {
      hash ^= c;
      hash *= 0x100000001b3ULL;
    }
  };
  feed(problem_label);
  feed("\x1f");
  feed(optimizer_label);
  feed("\x1f");
  feed(std::to_string(run));
  // One SplitMix64 step decorrelates seeds whose hashes differ in few bits.
  std::uint64_t state = master_seed ^ hash;
  return splitmix64(state);
}

}  // namespace optbench
