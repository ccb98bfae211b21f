#include "optbench/harness/suite.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "optbench/core/errors.hpp"
#include "optbench/core/rng.hpp"
#include "optbench/harness/json_io.hpp"
#include "optbench/harness/plugin.hpp"
#include "optbench/optimizers/registry.hpp"
#include "optbench/problems/registry.hpp"

namespace optbench {

namespace {

using nlohmann::json;

// A value as a message quotes it: its JSON text, cut to a short prefix (a
// suite entry may be megabytes of text).
std::string shown(const json& v) { return shorten_for_message(v.dump()); }

std::string type_name(const json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return "integer";
  if (v.is_number_float()) return "number";
  return v.type_name();
}

void check_keys(const json& object, const std::string& path,
                std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : object.items()) {
    (void)value;
    bool known = key == "$schema" || key == "_comment";  // editor metadata, ignored
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string names;
      for (const char* a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
      throw ConfigError(path + ": unknown key '" + shorten_for_message(key) + "' (allowed: " + names +
                        ")");
    }
  }
}

const json& require(const json& object, const std::string& path, const char* key) {
  if (!object.contains(key)) throw ConfigError(path + "." + key + " is required but missing");
  return object.at(key);
}

const json& require_object(const json& v, const std::string& path) {
  if (!v.is_object())
    throw ConfigError(path + " must be an object, got " + type_name(v) + " " + shown(v));
  return v;
}

// Calls entry(object, path) for each entry of document[key], which must be a
// non-empty array of objects; `path` is "<root>.<key>[i]".
template <class Entry>
void for_each_entry(const json& document, const std::string& root, const char* key, Entry&& entry) {
  const std::string list_path = root + "." + key;
  const json& list = require(document, root, key);
  if (!list.is_array() || list.empty())
    throw ConfigError(list_path + " must be a non-empty array, got " + shown(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = list_path + "[" + std::to_string(i) + "]";
    entry(require_object(list[i], path), path);
  }
}

std::string require_string(const json& v, const std::string& path) {
  if (!v.is_string())
    throw ConfigError(path + " must be a string, got " + type_name(v) + " " + shown(v));
  return v.get<std::string>();
}

// Integers must be written as JSON integers (30, not 30.0 or "30").
std::int64_t require_integer(const json& v, const std::string& path, std::int64_t lo,
                             std::int64_t hi) {
  if (!v.is_number_integer() && !v.is_number_unsigned())
    throw ConfigError(path + " must be an integer, got " + type_name(v) + " " + shown(v));
  if (v.is_number_unsigned() && v.get<std::uint64_t>() >
                                    static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throw ConfigError(path + " = " + shown(v) + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  const auto value = v.get<std::int64_t>();
  if (value < lo || value > hi)
    throw ConfigError(path + " = " + shown(v) + " is out of range [" + std::to_string(lo) + ", " +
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
    throw ConfigError(path + " = '" + shorten_for_message(label) +
                      "' is not a valid label (1-64 characters from A-Z a-z 0-9 - _ . +, "
                      "starting with a letter or digit)");
  return label;
}

std::vector<double> parse_targets(const json& v, const std::string& path) {
  if (!v.is_array()) throw ConfigError(path + " must be an array of numbers, got " + shown(v));
  std::vector<double> targets;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    if (!v[i].is_number()) throw ConfigError(item + " must be a number, got " + shown(v[i]));
    const double t = v[i].get<double>();
    if (!std::isfinite(t)) throw ConfigError(item + " must be finite, got " + shown(v[i]));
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
std::unique_ptr<T> validate_entry(const Registry<T>& registry, const std::string& name,
                                  const json& given, const std::string& name_path,
                                  const std::string& params_path) {
  const RegistryEntry<T>* entry = nullptr;
  try {
    entry = &registry.find(name);
  } catch (const ConfigError& e) {
    throw ConfigError(name_path + ": " + e.what());
  }
  // The declared specs first: their messages then carry the full field path.
  Parameters::parse(params_path, entry->parameters, given);
  try {
    return entry->make(given);
  } catch (const std::exception& e) {
    throw ConfigError(params_path + ": " + e.what());
  }
}

// `options` with each relative path of a `paths` option of `entry` resolved
// against `base_dir` (the suite file's folder); a comma-separated value is
// resolved element by element. A relative path that names nothing there but
// does from the working directory is kept as written, with a note.
json resolve_option_paths(const RegistryEntry<Problem>& entry, json options,
                          const std::filesystem::path& base_dir, const std::string& where) {
  if (base_dir.empty()) return options;
  for (const auto& spec : entry.parameters) {
    if (!spec.paths || !options.contains(spec.name) || !options.at(spec.name).is_string()) continue;
    const std::string value = options.at(spec.name).get<std::string>();
    std::string resolved;
    std::size_t start = 0;
    while (start <= value.size()) {
      const std::size_t comma = std::min(value.find(',', start), value.size());
      std::string item = value.substr(start, comma - start);
      const std::filesystem::path file(item);
      if (!item.empty() && file.is_relative()) {
        std::error_code error;
        const std::filesystem::path beside = base_dir / file;
        if (std::filesystem::exists(beside, error) || !std::filesystem::exists(file, error))
          item = beside.string();
        else
          std::cerr << "optbench: note: " << where << "." << spec.name << " = '" << file.string()
                    << "' is not in the suite file's folder '" << base_dir.string()
                    << "'; taken relative to the working directory (suite files name paths "
                       "relative to their own folder)\n";
      }
      resolved += (start ? "," : "") + item;
      start = comma + 1;
    }
    options[spec.name] = resolved;
  }
  return options;
}

// A grid value as it appears in a label: strings as they are, numbers as JSON.
std::string label_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Expands a problem entry's "grid" (an object of non-empty arrays of scalar
// option values) into the cartesian product of its values, in the order of
// the grid's keys (alphabetical) with the last key varying fastest.
std::vector<json> expand_grid(const json& grid, const json& options, const std::string& path) {
  require_object(grid, path);
  if (grid.empty()) throw ConfigError(path + " must name at least one option");
  std::vector<std::pair<std::string, const json*>> axes;
  for (const auto& [key, values] : grid.items()) {
    const std::string item = path + "." + key;
    if (!values.is_array() || values.empty())
      throw ConfigError(item + " must be a non-empty array of option values, got " + shown(values));
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!values[i].is_primitive() || values[i].is_null())
        throw ConfigError(item + "[" + std::to_string(i) + "] must be a number, string or "
                          "boolean, got " + shown(values[i]));
    if (options.contains(key))
      throw ConfigError(item + ": option '" + key + "' is given both in options and in grid");
    axes.emplace_back(key, &values);
  }
  std::vector<json> out;
  std::vector<std::size_t> at(axes.size(), 0);
  while (true) {
    json point = json::object();
    for (std::size_t a = 0; a < axes.size(); ++a) point[axes[a].first] = (*axes[a].second)[at[a]];
    out.push_back(std::move(point));
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].second->size()) at[--a] = 0;
    if (a == 0) break;
    if (out.size() > 100000) throw ConfigError(path + " expands into more than 100000 problems");
  }
  return out;
}

// The label of one grid point: each "{key}" of the template replaced by the
// point's value; keys the template does not mention are appended as "-keyvalue".
std::string grid_label(std::string label, const json& point) {
  for (const auto& [key, value] : point.items()) {
    const std::string placeholder = "{" + key + "}";
    const auto at = label.find(placeholder);
    if (at == std::string::npos)
      label += "-" + key + label_text(value);
    else
      for (auto pos = at; pos != std::string::npos; pos = label.find(placeholder, pos))
        label.replace(pos, placeholder.size(), label_text(value));
  }
  return label;
}

std::vector<double> parse_precisions(const json& v, const std::string& path) {
  std::vector<double> precisions = parse_targets(v, path);
  for (std::size_t i = 0; i < precisions.size(); ++i)
    if (!(precisions[i] > 0.0))
      throw ConfigError(path + " must hold positive precisions (f - f_opt), got " +
                        json(precisions[i]).dump());
  return precisions;
}

// "plugins": paths relative to the suite file's folder (strings), or the
// canonical {"file", "path"} objects of a stored suite.json (loaded from
// "path", where the suite that wrote it found them).
std::vector<SuitePlugin> load_suite_plugins(const json& list, const std::filesystem::path& base_dir,
                                            SuiteUse use) {
  const std::string path = "suite.plugins";
  if (!list.is_array())
    throw ConfigError(path + " must be an array of shared-library paths, got " + type_name(list));
  std::vector<SuitePlugin> plugins;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    SuitePlugin plugin;
    std::filesystem::path file;
    if (list[i].is_object()) {
      check_keys(list[i], item, {"file", "path"});
      plugin.file = require_string(require(list[i], item, "file"), item + ".file");
      file = require_string(require(list[i], item, "path"), item + ".path");
    } else {
      plugin.file = require_string(list[i], item);
      file = plugin.file;
      if (file.is_relative() && !base_dir.empty()) file = base_dir / file;
    }
    if (plugin.file.empty()) throw ConfigError(item + " must not be empty");
    if (use == SuiteUse::results) {
      try {
        plugin.path = load_plugin(file, item).path;
      } catch (const ConfigError&) {
        plugin.path = file;  // readers need no plugin: its entries are taken as stored
      }
      plugins.push_back(std::move(plugin));
      continue;
    }
    plugin.path = load_plugin(file, item).path;
    plugins.push_back(std::move(plugin));
  }
  return plugins;
}

}  // namespace

Suite parse_suite(const json& document, const std::filesystem::path& base_dir, SuiteUse use) {
  const std::string root = "suite";
  require_object(document, root);
  check_keys(document, root,
             {"name", "description", "master_seed", "runs", "budget", "max_evaluation_seconds",
              "targets", "target_precisions", "problems", "optimizers", "plugins"});
  Suite suite;
  // Plugins first: their problems and optimisers are validated below.
  if (document.contains("plugins"))
    suite.plugins = load_suite_plugins(document.at("plugins"), base_dir, use);
  suite.name = require_label(require(document, root, "name"), root + ".name");
  if (document.contains("description"))
    suite.description = require_string(document.at("description"), root + ".description");
  {
    const json& seed = require(document, root, "master_seed");
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
      throw ConfigError(root + ".master_seed must be a non-negative integer, got " +
                        type_name(seed) + " " + shown(seed));
    suite.master_seed = seed.get<std::uint64_t>();
  }
  suite.runs = static_cast<int>(
      require_integer(require(document, root, "runs"), root + ".runs", 1, 100000));

  const std::string budget_path = root + ".budget";
  const json& budget = require_object(require(document, root, "budget"), budget_path);
  check_keys(budget, budget_path, {"evaluations", "evaluations_per_dimension", "iterations"});
  // "evaluations": null is how the canonical form of a per-dimension budget reads.
  const bool fixed = budget.contains("evaluations") && !budget.at("evaluations").is_null();
  const bool per_dimension = budget.contains("evaluations_per_dimension");
  if (!fixed && !per_dimension)
    throw ConfigError(budget_path + ".evaluations is required (or " + budget_path +
                      ".evaluations_per_dimension)");
  if (fixed && per_dimension)
    throw ConfigError(budget_path +
                      ": give either 'evaluations' (per run) or 'evaluations_per_dimension' "
                      "(per run and variable), not both");
  if (fixed) {
    suite.termination.max_evaluations = require_integer(
        budget.at("evaluations"), budget_path + ".evaluations", 1, std::int64_t{1} << 40);
  } else {
    suite.evaluations_per_dimension =
        require_integer(budget.at("evaluations_per_dimension"),
                        budget_path + ".evaluations_per_dimension", 1, std::int64_t{1} << 30);
    suite.termination.max_evaluations = 0;
  }
  if (budget.contains("iterations") && !budget.at("iterations").is_null())
    suite.termination.max_iterations = require_integer(
        budget.at("iterations"), budget_path + ".iterations", 1, std::int64_t{1} << 40);

  if (document.contains("max_evaluation_seconds")) {
    const std::string path = root + ".max_evaluation_seconds";
    const json& limit = document.at("max_evaluation_seconds");
    if (!limit.is_number())
      throw ConfigError(path + " must be a number of seconds, got " + type_name(limit) + " " +
                        shown(limit));
    const double seconds = limit.get<double>();
    // JSON has no NaN or infinity literal, but an overflowing literal is
    // rejected by the parser and a huge one is still finite: check anyway.
    if (!std::isfinite(seconds) || !(seconds > 0.0))
      throw ConfigError(path + " = " + shown(limit) + " must be finite and > 0 (seconds)");
    suite.max_evaluation_seconds = seconds;
  }

  if (document.contains("targets") && document.contains("target_precisions"))
    throw ConfigError(root + ": give either 'targets' or 'target_precisions', not both");
  std::vector<double> default_targets, default_precisions;
  if (document.contains("targets"))
    default_targets = parse_targets(document.at("targets"), root + ".targets");
  if (document.contains("target_precisions"))
    default_precisions =
        parse_precisions(document.at("target_precisions"), root + ".target_precisions");

  std::set<std::string> problem_labels;
  for_each_entry(document, root, "problems", [&](const json& p, const std::string& path) {
    check_keys(p, path,
               {"label", "name", "options", "grid", "targets", "target_precisions", "evaluations"});
    std::int64_t evaluations = 0;  // this entry's own budget, if given
    if (p.contains("evaluations"))
      evaluations = require_integer(p.at("evaluations"), path + ".evaluations", 1,
                                    std::int64_t{1} << 40);
    const std::string name = require_string(require(p, path, "name"), path + ".name");
    const json options = p.contains("options") ? p.at("options") : json::object();
    require_object(options, path + ".options");
    if (p.contains("targets") && p.contains("target_precisions"))
      throw ConfigError(path + ": give either 'targets' or 'target_precisions', not both");
    std::vector<double> targets = default_targets, precisions = default_precisions;
    if (p.contains("targets")) {
      targets = parse_targets(p.at("targets"), path + ".targets");
      precisions.clear();
    }
    if (p.contains("target_precisions")) {
      precisions = parse_precisions(p.at("target_precisions"), path + ".target_precisions");
      targets.clear();
    }
    // One entry, or one per point of its grid.
    std::vector<json> points{json::object()};
    std::string label_template =
        p.contains("label") ? require_string(p.at("label"), path + ".label") : name;
    if (p.contains("grid")) points = expand_grid(p.at("grid"), options, path + ".grid");
    for (const json& point : points) {
      const std::string where = p.contains("grid") ? path + " " + shown(point) : path;
      json instance_options = options;
      for (const auto& [key, value] : point.items()) instance_options[key] = value;
      SuiteProblem sp;
      sp.name = name;
      sp.label = require_label(json(grid_label(label_template, point)),
                               where + (p.contains("label") ? ".label" : ".name"));
      if (!problem_labels.insert(sp.label).second)
        throw ConfigError(where + ".label = '" + sp.label +
                          "' is used twice; give each problem instance its own label");
      std::unique_ptr<Problem> problem;
      try {
        const auto& registry = problem_registry();
        problem = validate_entry(registry, sp.name,
                                 use == SuiteUse::run && registry.contains(sp.name)
                                     ? resolve_option_paths(registry.find(sp.name), instance_options,
                                                            base_dir, where + ".options")
                                     : instance_options,
                                 path + ".name", where + ".options");
      } catch (const ConfigError& e) {
        if (use != SuiteUse::results) throw;
        if (suite.evaluations_per_dimension > 0 && evaluations == 0)
          throw ConfigError(where + ": the budget per dimension needs the problem's dimension, "
                            "and it cannot be built here (" + e.what() + ")");
        if (!precisions.empty())
          throw ConfigError(where + ".target_precisions need the problem's optimum, and it "
                            "cannot be built here (" + e.what() + ")");
      }
      sp.options = std::move(instance_options);
      if (problem) {
        sp.dimension = static_cast<std::int64_t>(problem->dimension());
      } else if (sp.options.contains("dimension") && sp.options.at("dimension").is_number_integer()) {
        sp.dimension = sp.options.at("dimension").get<std::int64_t>();
      }
      sp.max_evaluations = evaluations > 0 ? evaluations
                           : suite.evaluations_per_dimension > 0
                               ? suite.evaluations_per_dimension * sp.dimension
                               : suite.termination.max_evaluations;
      sp.targets = targets;
      if (!precisions.empty()) {
        const auto optimum = problem->known_optimum();
        if (!optimum)
          throw ConfigError(where + ".target_precisions: problem '" + problem->name() +
                            "' has no known optimum, so precisions f - f_opt are undefined");
        for (double precision : precisions) sp.targets.push_back(*optimum + precision);
      }
      if (use == SuiteUse::run) sp.instance = std::move(problem);  // readers evaluate nothing
      suite.problems.push_back(std::move(sp));
    }
  });

  std::set<std::string> optimizer_labels;
  for_each_entry(document, root, "optimizers", [&](const json& o, const std::string& path) {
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
    try {
      validate_entry(optimizer_registry(), so.name, parameters, path + ".name",
                     path + ".parameters");
    } catch (const ConfigError&) {
      if (use != SuiteUse::results) throw;  // readers take it as stored
    }
    so.parameters = parameters;
    suite.optimizers.push_back(std::move(so));
  });
  return suite;
}

Suite load_suite_file(const std::filesystem::path& path) {
  // Bounded size, depth and no duplicate keys (harness/json_io.hpp).
  const std::string field = "suite file '" + path.string() + "'";
  const json document = parse_json_text(field, read_text_file(field, path));
  try {
    return parse_suite(document, path.parent_path().empty() ? std::filesystem::path(".")
                                                            : path.parent_path());
  } catch (const ConfigError& e) {
    throw ConfigError("suite file '" + path.string() + "': " + e.what());
  }
}

json suite_to_json(const Suite& suite) {
  json problems = json::array();
  for (const auto& p : suite.problems) {
    json entry{{"label", p.label},
               {"name", p.name},
               {"options", p.options},
               {"targets", p.targets}};
    // Per-problem budgets only where they differ from budget.evaluations (so
    // results directories of fixed-budget suites still match on --resume).
    if (p.max_evaluations != suite.termination.max_evaluations)
      entry["evaluations"] = p.max_evaluations;
    problems.push_back(std::move(entry));
  }
  json optimizers = json::array();
  for (const auto& o : suite.optimizers)
    optimizers.push_back(
        {{"label", o.label}, {"name", o.name}, {"parameters", o.parameters}});
  json budget{{"evaluations", suite.termination.max_evaluations}};
  if (suite.evaluations_per_dimension > 0)  // per problem: problems[i].evaluations
    budget = {{"evaluations", nullptr},
              {"evaluations_per_dimension", suite.evaluations_per_dimension}};
  if (suite.termination.max_iterations) budget["iterations"] = *suite.termination.max_iterations;
  json canonical{{"name", suite.name},         {"description", suite.description},
                 {"master_seed", suite.master_seed}, {"runs", suite.runs},
                 {"budget", budget},           {"problems", problems},
                 {"optimizers", optimizers}};
  // Only when set, so results directories written before the field existed
  // still match their suite on --resume.
  if (suite.max_evaluation_seconds > 0.0)
    canonical["max_evaluation_seconds"] = suite.max_evaluation_seconds;
  if (!suite.plugins.empty()) {
    json plugins = json::array();
    for (const auto& p : suite.plugins) plugins.push_back({{"file", p.file}, {"path", p.path.string()}});
    canonical["plugins"] = plugins;
  }
  return canonical;
}

namespace {

// A canonical suite without what does not define the experiment.
json experiment_of(json suite) {
  if (suite.is_object()) suite.erase("plugins");
  return suite;
}

// The entry of `list` whose "label" is `label`, or nullptr.
const json* find_labelled(const json& list, const std::string& label) {
  if (!list.is_array()) return nullptr;
  for (const auto& entry : list)
    if (entry.is_object() && entry.value("label", std::string()) == label) return &entry;
  return nullptr;
}

void require_equal(const json& stored, const json& candidate, const char* key,
                   const std::string& field) {
  const json none;
  const json& a = stored.contains(key) ? stored.at(key) : none;
  const json& b = candidate.contains(key) ? candidate.at(key) : none;
  if (a != b)
    throw ConfigError(field + " differs from the results directory's suite (" + shown(a) +
                      " there, " + shown(b) + " here): its run files would no longer belong "
                      "to this suite; use a new output directory");
}

// Every stored entry of `key` ("problems" or "optimizers") must be in the
// candidate with the same definition; new ones may be added.
void require_kept(const json& stored, const json& candidate, const char* key,
                  std::initializer_list<const char*> fields) {
  for (const auto& entry : stored.at(key)) {
    const std::string label = entry.value("label", std::string());
    const std::string where = std::string("suite.") + key + "['" + label + "']";
    const json* now = find_labelled(candidate.at(key), label);
    if (!now)
      throw ConfigError(where + " is in the results directory's suite but not in this one: a "
                        "grown suite may add problems and optimisers, not drop them");
    for (const char* field : fields) require_equal(entry, *now, field, where + "." + field);
  }
}

}  // namespace

bool same_experiment(const json& stored, const json& candidate) {
  return experiment_of(stored) == experiment_of(candidate);
}

void check_suite_extends(const json& stored_in, const json& candidate_in) {
  const json stored = experiment_of(stored_in), candidate = experiment_of(candidate_in);
  if (!stored.is_object() || !stored.contains("problems") || !stored.contains("optimizers"))
    throw ConfigError("the results directory's suite.json is not a suite; use a new output "
                      "directory");
  for (const char* key : {"name", "master_seed", "budget", "max_evaluation_seconds"})
    require_equal(stored, candidate, key, std::string("suite.") + key);
  const std::int64_t runs_then = stored.value("runs", std::int64_t{0});
  const std::int64_t runs_now = candidate.value("runs", std::int64_t{0});
  if (runs_now < runs_then)
    throw ConfigError("suite.runs = " + std::to_string(runs_now) + " is less than the " +
                      std::to_string(runs_then) + " of the results directory's suite: a grown "
                      "suite may add runs, not drop them");
  require_kept(stored, candidate, "problems", {"name", "options", "evaluations"});
  require_kept(stored, candidate, "optimizers", {"name", "parameters"});
}

Termination problem_termination(const Suite& suite, const SuiteProblem& problem) {
  Termination termination = suite.termination;
  termination.max_evaluations = problem.max_evaluations;
  return termination;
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
