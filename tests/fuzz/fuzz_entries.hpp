#pragma once
// One entry per parser of outside input. Each feeds raw bytes to the parser
// and accepts exactly two outcomes: a parsed value, or a ConfigError (the
// project's "bad input" error). Anything else escapes: another exception type,
// a crash, or a sanitizer report. libFuzzer drives these (fuzz_target.cpp) and
// the corpus replay test (corpus_replay_test.cpp) runs them on the kept inputs.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace optbench::fuzz {

void suite_file(std::string_view bytes);     // parse_suite (harness/suite.hpp)
void model_file(std::string_view bytes);     // heli::model_from_json
void flight_record(std::string_view bytes);  // sysid::parse_flight_record
void cli_values(std::string_view bytes);     // parse_finite_number, parse_json_text
void parameters(std::string_view bytes);     // Parameters::parse + make, every registry entry
void cli_lists(std::string_view bytes);      // parse_number_list (`--x 3,3,3,0,...`)
void command_reply(std::string_view bytes);  // command::read_reply (an external program's reply)

using Entry = void (*)(std::string_view);
struct Target {
  const char* name;  // also the corpus folder: tests/fuzz/corpus/<name>/
  Entry entry;
};
const std::vector<Target>& targets();

}  // namespace optbench::fuzz
