#pragma once
// Declared, validated algorithm parameters. Each optimiser lists its
// parameters once (name, kind, default, range, meaning); the same list drives
// JSON validation, `optbench list` and the record written into result files.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace optbench {

struct ParameterSpec {
  enum class Kind { integer, real, choice, text };
  std::string name;
  Kind kind = Kind::real;
  double default_value = 0.0;        // integer / real
  double min_value = 0.0;            // inclusive
  double max_value = 0.0;            // inclusive
  std::vector<std::string> choices;  // choice: the first is the default; text: {default}
  std::string description;
  // choice: retired names still accepted, each standing for one of `choices`
  // (old suite files keep working; the record names the choice).
  std::vector<std::pair<std::string, std::string>> aliases = {};
  // text: a file path, or a comma-separated list of them; a suite file
  // resolves relative ones against its own folder (harness/README.md).
  bool paths = false;

  static ParameterSpec integer(std::string name, long def, long lo, long hi, std::string what);
  static ParameterSpec real(std::string name, double def, double lo, double hi, std::string what);
  static ParameterSpec choice(std::string name, std::vector<std::string> options, std::string what);
  // Free text (e.g. a file path); `def` may be empty.
  static ParameterSpec text(std::string name, std::string def, std::string what);
  // Text naming a file, or comma-separated files (`paths` set).
  static ParameterSpec file(std::string name, std::string def, std::string what);
  // This choice, also accepting `retired` as a name of `choice`.
  ParameterSpec alias(std::string retired, std::string choice) &&;
};

// Values after validation: every declared parameter has a value; `given`
// tells which were set explicitly (presets fill in only the others).
class Parameters {
 public:
  [[nodiscard]] double real(const std::string& name) const;
  [[nodiscard]] long integer(const std::string& name) const;
  [[nodiscard]] const std::string& choice(const std::string& name) const;
  [[nodiscard]] const std::string& text(const std::string& name) const { return choice(name); }
  [[nodiscard]] bool given(const std::string& name) const;
  // Presets and derived defaults overwrite values after parsing.
  void set_real(const std::string& name, double value);
  void set_integer(const std::string& name, long value);
  // `value` must be one of the declared choices (presets pass literals).
  void set_choice(const std::string& name, const std::string& value);
  // Takes the value of `name` from `other` (parsed from the same specs).
  void take(const std::string& name, const Parameters& other);

  // Every value, typed as declared (integers as JSON integers): the record
  // written into result files and returned by Optimizer::parameters().
  [[nodiscard]] nlohmann::json to_json() const;

  // Validates `given` against `specs`: rejects non-objects, unknown keys, wrong
  // types, non-finite numbers and out-of-range values with a ConfigError whose
  // message names `owner`, the field and the value.
  static Parameters parse(const std::string& owner, const std::vector<ParameterSpec>& specs,
                          const nlohmann::json& given);

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
  std::map<std::string, bool> given_;
  std::map<std::string, ParameterSpec::Kind> kinds_;
};

// Human-readable one-line-per-parameter description, for `optbench list`.
std::string describe(const std::vector<ParameterSpec>& specs);
// Specs as JSON (name, kind, default, range, description).
nlohmann::json specs_to_json(const std::vector<ParameterSpec>& specs);

}  // namespace optbench
