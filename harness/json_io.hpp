#pragma once
// Parsing of outside text (command-line values, JSON snippets) with errors
// that name the field and the offending value.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace optbench {

// Parses `text` as JSON; ConfigError "<field>: invalid JSON (...)" otherwise.
nlohmann::json parse_json_text(const std::string& field, const std::string& text);
// Parses a whole string as a finite double; ConfigError naming field and text.
double parse_finite_number(const std::string& field, const std::string& text);

}  // namespace optbench
