#include "harness/json_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"

namespace optbench {

nlohmann::json parse_json_text(const std::string& field, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw ConfigError(field + ": invalid JSON '" + text + "' (" + e.what() + ")");
  }
}

double parse_finite_number(const std::string& field, const std::string& text) {
  if (text.empty()) throw ConfigError(field + ": expected a number, got an empty value");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE)
    throw ConfigError(field + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) throw ConfigError(field + ": '" + text + "' is not finite");
  return value;
}

}  // namespace optbench
