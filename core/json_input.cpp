#include "json_input.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "file_io.hpp"

namespace optbench {

namespace {
// Length of the well-formed UTF-8 sequence starting at s[i] within s[0, end),
// 0 when there is none (Unicode 15, table 3-7).
std::size_t utf8_sequence_length(const std::string& s, std::size_t i, std::size_t end) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF)
    length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > end) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return length;
}
}  // namespace

std::string shorten_for_message(const std::string& text, std::size_t max_chars) {
  const std::size_t end = std::min(text.size(), max_chars);
  std::string out;
  out.reserve(end);
  for (std::size_t i = 0; i < end;) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    const std::size_t length = c >= 0x80 ? utf8_sequence_length(text, i, end) : 0;
    if (length > 0) {
      out.append(text, i, length);
      i += length;
      continue;
    }
    static constexpr char hex[] = "0123456789abcdef";
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 0xF];
    ++i;
  }
  if (text.size() > max_chars) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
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
      default: break;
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
