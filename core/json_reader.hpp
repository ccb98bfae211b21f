#pragma once
// The one reader of outside JSON files (suites, plant and model files, flight
// records): a value together with where it is, so every check fails with one
// message style, "<origin>: <path> <what>", naming the field (a path such as
// suite.problems[2].options.dimension) and quoting the value by a short
// prefix. Parse the text with core/json_input.hpp first (size, depth and
// duplicate-key limits); this reads the parsed document.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace optbench {

class JsonReader {
 public:
  // The document `value`, read from `origin` (e.g. "plant file 'p.json'";
  // empty: no prefix), named `root` in paths (e.g. "suite").
  JsonReader(const nlohmann::json& value, std::string origin, std::string root);

  [[nodiscard]] const nlohmann::json& value() const { return *value_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& origin() const { return origin_; }

  // ConfigError "<origin>: <path><what>"; `what` starts with its separator
  // (" must be ...", ": unknown ..."). Path and what are cut short.
  [[noreturn]] void fail(const std::string& what) const;
  // The value as a message quotes it: JSON text, at most 80 bytes.
  [[nodiscard]] std::string shown() const;
  // "integer" or "number" for numbers, else nlohmann's type name.
  [[nodiscard]] std::string type_name() const;

  // Navigation: members and items carry their path ("<path>.<key>", "<path>[i]").
  [[nodiscard]] bool has(const std::string& key) const;
  // The member `key`; "<path>.<key> is required but missing" when absent.
  [[nodiscard]] JsonReader at(const std::string& key) const;
  // The member `key`, or nothing when absent (or null, with `null_is_absent`).
  [[nodiscard]] std::optional<JsonReader> find(const std::string& key,
                                               bool null_is_absent = false) const;
  [[nodiscard]] JsonReader operator[](std::size_t i) const;
  // Every member (objects) with its path, in the document's key order.
  [[nodiscard]] std::vector<std::pair<std::string, JsonReader>> members() const;

  // Checks: each returns the value read, or fails naming the path and value.
  const JsonReader& object() const;  // " must be an object, got <type> <value>"
  // Members other than `allowed` fail ": unknown key 'k' (allowed: ...)";
  // with `editor_metadata`, "$schema" and "_comment" are allowed too.
  void only_keys(std::initializer_list<const char*> allowed, bool editor_metadata = false) const;
  // The array's size; " must be a non-empty array, got <value>" (or "an array").
  std::size_t array(bool non_empty) const;
  [[nodiscard]] std::string string() const;    // " must be a string, got <type> <value>"
  [[nodiscard]] double finite_number() const;  // " must be a number" / " must be finite"
  // A JSON integer (30, not 30.0 or "30") in [lo, hi]; " = v is out of range [lo, hi]".
  [[nodiscard]] std::int64_t integer(std::int64_t lo, std::int64_t hi) const;

 private:
  JsonReader(const nlohmann::json& value, std::string origin, std::string path, int);
  const nlohmann::json* value_;
  std::string origin_, path_;
};

}  // namespace optbench
