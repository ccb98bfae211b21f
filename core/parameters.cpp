#include "parameters.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "errors.hpp"

namespace optbench {

ParameterSpec ParameterSpec::integer(std::string name, long def, long lo, long hi,
                                     std::string what) {
  return {std::move(name),         Kind::integer,           static_cast<double>(def),
          static_cast<double>(lo), static_cast<double>(hi), {},
          std::move(what)};
}
ParameterSpec ParameterSpec::real(std::string name, double def, double lo, double hi,
                                  std::string what) {
  return {std::move(name), Kind::real, def, lo, hi, {}, std::move(what)};
}
ParameterSpec ParameterSpec::choice(std::string name, std::vector<std::string> options,
                                    std::string what) {
  return {std::move(name), Kind::choice, 0.0, 0.0, 0.0, std::move(options), std::move(what)};
}

ParameterSpec ParameterSpec::text(std::string name, std::string def, std::string what) {
  return {std::move(name), Kind::text, 0.0, 0.0, 0.0, {std::move(def)}, std::move(what)};
}

ParameterSpec ParameterSpec::file(std::string name, std::string def, std::string what) {
  ParameterSpec spec = text(std::move(name), std::move(def), std::move(what));
  spec.paths = true;
  return spec;
}

ParameterSpec ParameterSpec::alias(std::string retired, std::string choice) && {
  aliases.emplace_back(std::move(retired), std::move(choice));
  return std::move(*this);
}

double Parameters::real(const std::string& name) const { return numbers_.at(name); }
long Parameters::integer(const std::string& name) const {
  return static_cast<long>(numbers_.at(name));
}
const std::string& Parameters::choice(const std::string& name) const { return choices_.at(name); }
bool Parameters::given(const std::string& name) const {
  auto it = given_.find(name);
  return it != given_.end() && it->second;
}
void Parameters::set_real(const std::string& name, double value) { numbers_.at(name) = value; }
void Parameters::set_integer(const std::string& name, long value) {
  numbers_.at(name) = static_cast<double>(value);
}
void Parameters::set_choice(const std::string& name, const std::string& value) {
  choices_.at(name) = value;
}
void Parameters::take(const std::string& name, const Parameters& other) {
  if (const auto it = other.numbers_.find(name); it != other.numbers_.end())
    numbers_.at(name) = it->second;
  else
    choices_.at(name) = other.choices_.at(name);
}

nlohmann::json Parameters::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, kind] : kinds_) {
    switch (kind) {
      case ParameterSpec::Kind::integer: out[name] = static_cast<long>(numbers_.at(name)); break;
      case ParameterSpec::Kind::real: out[name] = numbers_.at(name); break;
      case ParameterSpec::Kind::choice:
      case ParameterSpec::Kind::text: out[name] = choices_.at(name); break;
    }
  }
  return out;
}

namespace {

std::string range_text(const ParameterSpec& s) {
  std::ostringstream os;
  os << "[" << s.min_value << ", " << s.max_value << "]";
  return os.str();
}

}  // namespace

Parameters Parameters::parse(const std::string& owner, const std::vector<ParameterSpec>& specs,
                             const nlohmann::json& given) {
  if (!given.is_null() && !given.is_object())
    throw ConfigError(owner + ": parameters must be a JSON object, got " + given.dump());
  Parameters out;
  if (given.is_object()) {
    for (const auto& [key, value] : given.items()) {
      bool known = false;
      for (const auto& s : specs) known = known || s.name == key;
      if (!known) {
        std::string names;
        for (const auto& s : specs) names += (names.empty() ? "" : ", ") + s.name;
        throw ConfigError(owner + ": unknown parameter '" + key + "' (known: " + names + ")");
      }
    }
  }
  for (const auto& s : specs) {
    const bool present = given.is_object() && given.contains(s.name);
    out.given_[s.name] = present;
    out.kinds_[s.name] = s.kind;
    const std::string field = owner + "." + s.name;
    if (s.kind == ParameterSpec::Kind::text) {
      std::string value = s.choices.front();
      if (present) {
        const auto& v = given.at(s.name);
        if (!v.is_string()) throw ConfigError(field + " must be a string, got " + v.dump());
        value = v.get<std::string>();
      }
      out.choices_[s.name] = value;
      continue;
    }
    if (s.kind == ParameterSpec::Kind::choice) {
      std::string value = s.choices.front();
      if (present) {
        const auto& v = given.at(s.name);
        if (!v.is_string()) throw ConfigError(field + " must be a string, got " + v.dump());
        value = v.get<std::string>();
        for (const auto& [retired, choice] : s.aliases)
          if (value == retired) value = choice;
        bool ok = false;
        for (const auto& c : s.choices) ok = ok || c == value;
        if (!ok) {
          std::string names;
          for (const auto& c : s.choices) names += (names.empty() ? "" : ", ") + c;
          throw ConfigError(field + " = '" + value + "' is not one of: " + names);
        }
      }
      out.choices_[s.name] = value;
      continue;
    }
    double value = s.default_value;
    if (present) {
      const auto& v = given.at(s.name);
      if (!v.is_number()) throw ConfigError(field + " must be a number, got " + v.dump());
      value = v.get<double>();
      if (!std::isfinite(value)) throw ConfigError(field + " must be finite, got " + v.dump());
      if (s.kind == ParameterSpec::Kind::integer && std::floor(value) != value)
        throw ConfigError(field + " must be an integer, got " + v.dump());
      if (value < s.min_value || value > s.max_value)
        throw ConfigError(field + " = " + v.dump() + " is out of range " + range_text(s));
    }
    out.numbers_[s.name] = value;
  }
  return out;
}

std::string describe(const std::vector<ParameterSpec>& specs) {
  std::ostringstream os;
  for (const auto& s : specs) {
    os << "    " << s.name << " ";
    switch (s.kind) {
      case ParameterSpec::Kind::integer:
        os << "(integer, default " << static_cast<long>(s.default_value) << ", range "
           << range_text(s) << ")";
        break;
      case ParameterSpec::Kind::real:
        os << "(real, default " << s.default_value << ", range " << range_text(s) << ")";
        break;
      case ParameterSpec::Kind::text: os << "(text, default '" << s.choices.front() << "')"; break;
      case ParameterSpec::Kind::choice: {
        os << "(one of";
        for (const auto& c : s.choices) os << " " << c;
        os << "; default " << s.choices.front();
        for (const auto& [retired, choice] : s.aliases)
          os << "; '" << retired << "' means " << choice;
        os << ")";
        break;
      }
    }
    os << ": " << s.description << "\n";
  }
  return os.str();
}

nlohmann::json specs_to_json(const std::vector<ParameterSpec>& specs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : specs) {
    nlohmann::json j{{"name", s.name}, {"description", s.description}};
    switch (s.kind) {
      case ParameterSpec::Kind::integer:
        j["kind"] = "integer";
        j["default"] = static_cast<long>(s.default_value);
        j["min"] = static_cast<long>(s.min_value);
        j["max"] = static_cast<long>(s.max_value);
        break;
      case ParameterSpec::Kind::real:
        j["kind"] = "real";
        j["default"] = s.default_value;
        j["min"] = s.min_value;
        j["max"] = s.max_value;
        break;
      case ParameterSpec::Kind::text:
        j["kind"] = "text";
        j["default"] = s.choices.front();
        break;
      case ParameterSpec::Kind::choice:
        j["kind"] = "choice";
        j["choices"] = s.choices;
        j["default"] = s.choices.front();
        if (!s.aliases.empty()) {
          j["aliases"] = nlohmann::json::object();
          for (const auto& [retired, choice] : s.aliases) j["aliases"][retired] = choice;
        }
        break;
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace optbench
