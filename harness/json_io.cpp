#include "json_io.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include "../core/errors.hpp"

namespace optbench {

double parse_finite_number(const std::string& field, const std::string& text) {
  if (text.empty()) throw ConfigError(field + ": expected a number, got an empty value");
  // std::from_chars: locale-free, decimal only (no hex, no leading spaces).
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;  // "+1" is a number too
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range)
    throw ConfigError(field + ": '" + shorten_for_message(text) + "' is out of range");
  if (ec != std::errc{} || end != last || (first != text.data() && *first == '-'))
    throw ConfigError(field + ": '" + shorten_for_message(text) + "' is not a decimal number");
  if (!std::isfinite(value))
    throw ConfigError(field + ": '" + shorten_for_message(text) + "' is not finite");
  return value;
}

std::uint64_t parse_unsigned(const std::string& field, const std::string& text, std::uint64_t min,
                             std::uint64_t max) {
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value, 10);
  if (ec == std::errc::result_out_of_range ||
      (ec == std::errc{} && end == last && (value < min || value > max)))
    throw ConfigError(field + ": '" + shorten_for_message(text) + "' is out of range [" +
                      std::to_string(min) + ", " + std::to_string(max) + "]");
  if (text.empty() || ec != std::errc{} || end != last)
    throw ConfigError(field + ": '" + shorten_for_message(text) +
                      "' is not a non-negative decimal integer");
  return value;
}

std::vector<double> parse_number_list(const std::string& field, const std::string& text) {
  if (text.empty()) throw ConfigError(field + ": empty list (expected comma-separated numbers)");
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    values.push_back(parse_finite_number(field + "[" + std::to_string(values.size()) + "]", item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

}  // namespace optbench
