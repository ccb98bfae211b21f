#pragma once
// Parsing of outside text (command-line values, JSON snippets, suite, model
// and plant files) with errors that name the field and the offending value.
// Every parser of outside JSON goes through parse_json_text, which bounds the
// nesting depth and the size and refuses duplicate object keys, so a hostile
// or broken input is a ConfigError, never a stack overflow or a silent
// "last key wins". Messages quote at most a short prefix of the input.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

// kMaxJsonDepth, kMaxJsonBytes, shorten_for_message, parse_json_text and
// read_text_file live in core (the problem libraries parse their files with
// them too).
#include "../core/json_input.hpp"

namespace optbench {

// Parses a whole string as a finite decimal number ("3", "-0.5", "1e-3"),
// locale-free; hexadecimal ("0x3"), "inf", "nan", spaces and empty text are
// ConfigErrors naming field and text.
double parse_finite_number(const std::string& field, const std::string& text);
// Parses a whole string as a decimal unsigned integer in [min, max] ("-1",
// "18446744073709551616", "0x3", "1.5" are ConfigErrors naming field and text,
// never a wrap-around).
std::uint64_t parse_unsigned(const std::string& field, const std::string& text,
                             std::uint64_t min = 0,
                             std::uint64_t max = std::numeric_limits<std::uint64_t>::max());
// A comma-separated list of finite numbers ("3,3,3,0,0,0,0,0", as `--x`
// takes it); every item must be a number (so "1,,2", "1,2," and "" are
// errors naming the field, the item index and its text).
std::vector<double> parse_number_list(const std::string& field, const std::string& text);

}  // namespace optbench
