#pragma once
// Reading outside JSON (suite, model and plant files, command-line JSON)
// within limits: nesting depth and size bounded, duplicate object keys
// refused, messages quoting at most a short prefix of the input. A hostile or
// broken input is a ConfigError naming the field, never a stack overflow
// (every recursive consumer of a parsed value: dump, comparison,
// conversion), an endless read (/dev/zero) or a silent "last key wins".
#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace optbench {

// Limits on outside JSON: nesting depth (objects and arrays) and bytes.
inline constexpr int kMaxJsonDepth = 128;
inline constexpr std::size_t kMaxJsonBytes = std::size_t{16} << 20;  // 16 MiB

// `text` cut to at most `max_chars` bytes, "... (N bytes)" appended when cut,
// with every byte that is not printable UTF-8 (control characters, DEL,
// ill-formed or cut sequences) written as \xNN: messages quoting untrusted
// bytes stay valid UTF-8, so they can be printed and stored in JSON.
[[nodiscard]] std::string shorten_for_message(const std::string& text, std::size_t max_chars = 80);

// Parses `text` as JSON; ConfigError "<field> is not valid JSON: ..." otherwise,
// also for nesting deeper than kMaxJsonDepth, text over kMaxJsonBytes and a
// key repeated in one object (naming the key).
nlohmann::json parse_json_text(const std::string& field, const std::string& text);
// Reads a whole file of at most `max_bytes` (reading stops there, so
// /dev/zero is an error, not an endless read); ConfigError naming field and path.
std::string read_text_file(const std::string& field, const std::filesystem::path& path,
                           std::size_t max_bytes = kMaxJsonBytes);

}  // namespace optbench
