#include "json_reader.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json_input.hpp"

namespace optbench {

using nlohmann::json;

JsonReader::JsonReader(const json& value, std::string origin, std::string root)
    : value_(&value), origin_(std::move(origin)), path_(std::move(root)) {}

JsonReader::JsonReader(const json& value, std::string origin, std::string path, int)
    : value_(&value), origin_(std::move(origin)), path_(std::move(path)) {}

void JsonReader::fail(const std::string& what) const {
  // Paths and messages hold keys and names from the file: both are cut short
  // (a 50 MB key is quoted by its first characters and its size).
  throw ConfigError((origin_.empty() ? "" : origin_ + ": ") + shorten_for_message(path_, 200) +
                    shorten_for_message(what, 300));
}

std::string JsonReader::shown() const { return shorten_for_message(value_->dump()); }

std::string JsonReader::type_name() const {
  if (value_->is_number_integer() || value_->is_number_unsigned()) return "integer";
  if (value_->is_number_float()) return "number";
  return value_->type_name();
}

bool JsonReader::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::at(const std::string& key) const {
  if (!has(key)) fail("." + key + " is required but missing");
  return {value_->at(key), origin_, path_ + "." + key, 0};
}

std::optional<JsonReader> JsonReader::find(const std::string& key, bool null_is_absent) const {
  if (!has(key) || (null_is_absent && value_->at(key).is_null())) return std::nullopt;
  return JsonReader(value_->at(key), origin_, path_ + "." + key, 0);
}

JsonReader JsonReader::operator[](std::size_t i) const {
  return {value_->at(i), origin_, path_ + "[" + std::to_string(i) + "]", 0};
}

std::vector<std::pair<std::string, JsonReader>> JsonReader::members() const {
  std::vector<std::pair<std::string, JsonReader>> out;
  for (const auto& [key, value] : object().value_->items())
    out.emplace_back(key, JsonReader(value, origin_, path_ + "." + key, 0));
  return out;
}

const JsonReader& JsonReader::object() const {
  if (!value_->is_object()) fail(" must be an object, got " + type_name() + " " + shown());
  return *this;
}

void JsonReader::only_keys(std::initializer_list<const char*> allowed, bool editor_metadata) const {
  for (const auto& [key, value] : object().value_->items()) {
    (void)value;
    bool known = editor_metadata && (key == "$schema" || key == "_comment");
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string names;
      for (const char* a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
      fail(": unknown key '" + shorten_for_message(key) + "' (allowed: " + names + ")");
    }
  }
}

std::size_t JsonReader::array(bool non_empty) const {
  if (!value_->is_array() || (non_empty && value_->empty()))
    fail(std::string(non_empty ? " must be a non-empty array" : " must be an array") + ", got " +
         shown());
  return value_->size();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) fail(" must be a string, got " + type_name() + " " + shown());
  return value_->get<std::string>();
}

double JsonReader::finite_number() const {
  if (!value_->is_number()) fail(" must be a number, got " + shown());
  const double x = value_->get<double>();
  // JSON has no NaN or infinity literal, but a huge literal may still
  // overflow a double: check anyway.
  if (!std::isfinite(x)) fail(" must be finite, got " + shown());
  return x;
}

std::int64_t JsonReader::integer(std::int64_t lo, std::int64_t hi) const {
  const auto out_of_range = [&] {
    fail(" = " + shown() + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) +
         "]");
  };
  if (!value_->is_number_integer() && !value_->is_number_unsigned())
    fail(" must be an integer, got " + type_name() + " " + shown());
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    out_of_range();
  const auto value = value_->get<std::int64_t>();
  if (value < lo || value > hi) out_of_range();
  return value;
}

}  // namespace optbench
