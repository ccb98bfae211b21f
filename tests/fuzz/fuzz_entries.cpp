#include "tests/fuzz/fuzz_entries.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/json_io.hpp"
#include "../../harness/suite.hpp"
#include "../../optimizers/registry.hpp"
#include "../../problems/command/reply.hpp"
#include "../../problems/helicopter/model.hpp"
#include "../../problems/registry.hpp"
#include "../../problems/sysid/flight_record.hpp"

namespace optbench::fuzz {

namespace {
// The only error outside input may cause.
template <class Parse>
void expect_value_or_config_error(Parse&& parse) {
  try {
    parse();
  } catch (const ConfigError&) {
  }
}
}  // namespace

void suite_file(std::string_view bytes) {
  expect_value_or_config_error([&] {
    const Suite suite = parse_suite(parse_json_text("suite file", std::string(bytes)));
    // What the runner stores and compares on resume must round-trip.
    const Suite again = parse_suite(suite_to_json(suite));
    if (suite_to_json(again) != suite_to_json(suite))
      throw std::logic_error("suite_to_json does not round-trip");
  });
}

void model_file(std::string_view bytes) {
  expect_value_or_config_error([&] {
    const heli::Model model =
        heli::model_from_json(parse_json_text("model file", std::string(bytes)), "fuzz");
    const heli::Model again = heli::model_from_json(heli::model_to_json(model), "fuzz");
    if (again.values != model.values) throw std::logic_error("model_to_json does not round-trip");
  });
}

void flight_record(std::string_view bytes) {
  expect_value_or_config_error([&] {
    const sysid::FlightRecord record = sysid::parse_flight_record(std::string(bytes), "fuzz");
    if (!record.time.allFinite() || !record.inputs.allFinite() || !record.outputs.allFinite())
      throw std::logic_error("flight record accepted a non-finite number");
    (void)record.uniform_step();
  });
}

// First line: a number for parse_finite_number; the rest: a JSON value as
// given to --params / --problem-options.
void cli_values(std::string_view bytes) {
  const std::size_t newline = bytes.find('\n');
  const std::string number(bytes.substr(0, newline));
  const std::string rest(newline == std::string_view::npos ? "" : bytes.substr(newline + 1));
  expect_value_or_config_error([&] {
    const double value = parse_finite_number("--target", number);
    if (!std::isfinite(value)) throw std::logic_error("parse_finite_number returned non-finite");
  });
  expect_value_or_config_error([&] { (void)parse_json_text("--params", rest); });
}

// First byte picks a registry entry (optimisers, then problems); the rest is
// its parameter JSON, validated and then used to construct the object, as
// the suite loader and `optbench optimize` do.
void parameters(std::string_view bytes) {
  if (bytes.empty()) return;
  const auto& optimizers = optimizer_registry().entries();
  const auto& problems = problem_registry().entries();
  const std::size_t pick =
      static_cast<unsigned char>(bytes.front()) % (optimizers.size() + problems.size());
  const std::string text(bytes.substr(1));
  expect_value_or_config_error([&] {
    const nlohmann::json given = parse_json_text("parameters", text);
    if (pick < optimizers.size()) {
      const auto& entry = optimizers[pick];
      (void)Parameters::parse(entry.name, entry.parameters, given);
      (void)entry.make(given)->parameters().dump();
    } else {
      const auto& entry = problems[pick - optimizers.size()];
      (void)Parameters::parse(entry.name, entry.parameters, given);
      const auto problem = entry.make(given);
      (void)problem->bounds();
    }
  });
}

// A comma-separated vector as `optbench evaluate --x` takes it. An accepted
// list is non-empty, finite, has one value per comma + 1, and reads back the
// same when printed with 17 significant digits.
void cli_lists(std::string_view bytes) {
  const std::string text(bytes);
  expect_value_or_config_error([&] {
    const std::vector<double> values = parse_number_list("--x", text);
    const auto commas = static_cast<std::size_t>(std::count(text.begin(), text.end(), ','));
    if (values.size() != commas + 1) throw std::logic_error("parse_number_list lost an item");
    std::string printed;
    for (const double v : values) {
      if (!std::isfinite(v)) throw std::logic_error("parse_number_list returned non-finite");
      char item[40];
      std::snprintf(item, sizeof item, "%.17g", v);
      printed += (printed.empty() ? "" : ",") + std::string(item);
    }
    if (parse_number_list("--x", printed) != values)
      throw std::logic_error("parse_number_list does not round-trip");
  });
}

// One reply line of an external program (command problem) to request 1 with
// two candidates. Its error message quotes the reply: it must be valid UTF-8
// (storable in a run file's JSON) whatever the bytes were.
void command_reply(std::string_view bytes) {
  try {
    Eigen::VectorXd values(2);
    command::read_reply(std::string(bytes), 1, 2, values);
  } catch (const ConfigError& e) {
    (void)nlohmann::json(std::string(e.what())).dump();  // type_error 316 escapes on bad UTF-8
  }
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"suite_file", &suite_file},       {"model_file", &model_file},
      {"flight_record", &flight_record}, {"cli_values", &cli_values},
      {"parameters", &parameters},       {"cli_lists", &cli_lists},
      {"command_reply", &command_reply}};
  return all;
}

}  // namespace optbench::fuzz
