#pragma once
// Parsing of outside text (command-line values, JSON snippets) with errors
// that name the field and the offending value.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace optbench {

// Parses `text` as JSON; ConfigError "<field>: invalid JSON (...)" otherwise.
nlohmann::json parse_json_text(const std::string& field, const std::string& text);
// Parses a whole string as a finite double; ConfigError naming field and text.
double parse_finite_number(const std::string& field, const std::string& text);
// A comma-separated list of finite numbers ("3,3,3,0,0,0,0,0", as `--x`
// takes it); every item must be a number (so "1,,2", "1,2," and "" are
// errors naming the field, the item index and its text).
std::vector<double> parse_number_list(const std::string& field, const std::string& text);

}  // namespace optbench
