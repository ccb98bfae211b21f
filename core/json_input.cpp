#include "optbench/core/json_input.hpp"

#include <fstream>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "optbench/core/errors.hpp"
#include "optbench/core/file_io.hpp"

namespace optbench {

std::string shorten_for_message(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "... (" + std::to_string(text.size()) + " bytes)";
}

nlohmann::json parse_json_text(const std::string& field, const std::string& text) {
  using json = nlohmann::json;
  if (text.size() > kMaxJsonBytes)
    throw ConfigError(field + ": JSON text of " + std::to_string(text.size()) +
                      " bytes is over the limit of " + std::to_string(kMaxJsonBytes) + " bytes");
  // The parser itself is iterative; the callback bounds the depth (deep
  // values would overflow the stack of every recursive consumer: dump,
  // comparison, conversion) and keeps one key set per open object.
  std::vector<std::set<std::string>> keys;
  const json::parser_callback_t check = [&](int depth, json::parse_event_t event,
                                            json& parsed) -> bool {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth)
          throw ConfigError(field + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                            " levels");
        if (event == json::parse_event_t::object_start) keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case json::parse_event_t::key: {
        const auto& key = parsed.get_ref<const std::string&>();
        if (!keys.empty() && !keys.back().insert(key).second)
          throw ConfigError(field + ": duplicate key '" + shorten_for_message(key) +
                            "' in one JSON object");
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    return json::parse(text, check);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw ConfigError(field + " is not valid JSON: '" + shorten_for_message(text) + "' (" +
                      shorten_for_message(e.what(), 200) + ")");
  }
}

std::string read_text_file(const std::string& field, const std::filesystem::path& path,
                           std::size_t max_bytes) {
  check_readable_kind(field, path);  // a FIFO without a writer would block the open
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(field + ": cannot open '" + path.string() + "'");
  std::string text;
  char chunk[65536];
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > max_bytes)
      throw ConfigError(field + ": '" + path.string() + "' is larger than the limit of " +
                        std::to_string(max_bytes) + " bytes");
    text.append(chunk, got);
  }
  if (in.bad()) throw ConfigError(field + ": cannot read '" + path.string() + "'");
  return text;
}

}  // namespace optbench
