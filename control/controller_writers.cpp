#include "controller_writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "../core/errors.hpp"

namespace optbench::control {

namespace {

using nlohmann::json;

std::string number(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "NaN" : (x > 0 ? "Inf" : "-Inf");
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// A script begun with the lines both kinds start with: the format, the
// structure and the integrator convention, as comments starting with
// `comment`.
std::ostringstream script_start(const json& controller, const char* comment) {
  std::ostringstream out;
  out << comment << " Controller exported by optbench (" << controller.value("format", "") << ")\n"
      << comment << " " << controller.value("structure", "") << "\n";
  if (controller.contains("conventions"))
    out << comment
        << " Integrator sign: " << controller.at("conventions").value("integrator", std::string())
        << "\n";
  return out;
}

// The numbers of a JSON array, full precision, `separator` between them.
void write_numbers(std::ostream& out, const json& numbers, const char* separator) {
  for (std::size_t i = 0; i < numbers.size(); ++i)
    out << (i ? separator : "")
        << (numbers[i].is_null() ? std::string("NaN") : number(numbers[i].get<double>()));
}

bool numbers_only(const json& array) {
  return std::all_of(array.begin(), array.end(),
                     [](const json& v) { return v.is_number() || v.is_null(); });
}

// `value` as a MATLAB/Octave expression: numbers with 17 digits, strings in
// single quotes, null as [] (NaN inside a numeric array), arrays of numbers
// as row vectors, arrays of strings as cell arrays.
std::string matlab_value(const json& value) {
  std::ostringstream out;
  if (value.is_null()) {
    out << "[]";
  } else if (value.is_boolean()) {
    out << (value.get<bool>() ? "true" : "false");
  } else if (value.is_number()) {
    out << number(value.get<double>());
  } else if (value.is_string()) {
    std::string text = value.get<std::string>();
    out << "'";
    for (char ch : text) out << (ch == '\'' ? "''" : std::string(1, ch));
    out << "'";
  } else if (value.is_array() && numbers_only(value)) {
    out << "[";
    write_numbers(out, value, " ");
    out << "]";
  } else if (value.is_array()) {
    out << "{";
    for (std::size_t i = 0; i < value.size(); ++i) out << (i ? ", " : "") << matlab_value(value[i]);
    out << "}";
  } else {
    throw ConfigError("controller export: no MATLAB form for " + value.dump());
  }
  return out.str();
}

// Assignments `path = value;` for a JSON value: objects as struct fields,
// arrays of objects as struct arrays path(1), path(2), ...
void write_matlab_fields(std::ostream& out, const std::string& path, const json& value) {
  if (value.is_object()) {
    for (const auto& [key, v] : value.items()) write_matlab_fields(out, path + "." + key, v);
  } else if (value.is_array() && !value.empty() && value[0].is_object()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      write_matlab_fields(out, path + "(" + std::to_string(i + 1) + ")", value[i]);
  } else {
    out << path << " = " << matlab_value(value) << ";\n";
  }
}

// `value` as a Python literal (None, True, False, 17-digit floats, JSON
// string escapes, which Python reads alike).
std::string python_value(const json& value, int indent = 0) {
  std::ostringstream out;
  const std::string pad(static_cast<std::size_t>(indent + 4), ' ');
  if (value.is_null()) {
    out << "None";
  } else if (value.is_boolean()) {
    out << (value.get<bool>() ? "True" : "False");
  } else if (value.is_number()) {
    out << number(value.get<double>());
  } else if (value.is_string()) {
    out << value.dump();
  } else if (value.is_array()) {
    const bool flat = numbers_only(value);
    out << "[";
    for (std::size_t i = 0; i < value.size(); ++i)
      out << (i ? "," : "") << (flat ? (i ? " " : "") : "\n" + pad)
          << python_value(value[i], indent + 4);
    out << (flat || value.empty()
                ? "]"
                : "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]");
  } else {
    out << "{";
    std::size_t i = 0;
    for (const auto& [key, v] : value.items())
      out << (i++ ? "," : "") << "\n"
          << pad << json(key).dump() << ": " << python_value(v, indent + 4);
    out << (value.empty() ? "}" : "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}");
  }
  return out.str();
}

}  // namespace

std::string controller_to_matlab(const json& controller) {
  std::ostringstream out = script_start(controller, "%");
  out << "% Fields: ctrl.<matrix> (names in ctrl.names.<matrix>), ctrl.weights, "
         "ctrl.step_info(k),\n"
      << "% ctrl.margins(k), ctrl.conventions; [] where the JSON export has null.\n"
      << "ctrl = struct();\n";
  const json& matrices = controller.at("matrices");
  for (const auto& [name, m] : matrices.items()) {
    if (matrices.contains(name + "_matlab"))
      out << "% " << name << ": integrators x_i' = y - r; " << name
          << "_matlab is the same gain in MATLAB's lqi sign (x_i' = r - y)\n";
    out << "% " << name << ": rows";
    for (const auto& r : m.at("rows")) out << " " << r.get<std::string>();
    out << "; columns";
    for (const auto& c : m.at("columns")) out << " " << c.get<std::string>();
    out << "\nctrl." << name << " = [";
    const auto& values = m.at("values");
    for (std::size_t i = 0; i < values.size(); ++i) {
      write_numbers(out, values[i], " ");
      out << (i + 1 < values.size() ? ";\n  " : "");
    }
    out << "];\n";
    out << "ctrl.names." << name << ".rows = " << matlab_value(m.at("rows")) << ";\n"
        << "ctrl.names." << name << ".columns = " << matlab_value(m.at("columns")) << ";\n";
  }
  for (const auto& [key, value] : controller.items())
    if (key != "matrices") write_matlab_fields(out, "ctrl." + key, value);
  out << "ctrl.f = " << number(controller.at("weights").at("f").get<double>()) << ";\n"
      << "if exist('OCTAVE_VERSION', 'builtin')\n"
      << "  % Octave: ss() is in the control package (pkg install -forge control)\n"
      << "  try\n"
      << "    pkg load control\n"
      << "  catch\n"
      << "    warning('optbench:controller', 'Octave control package not loaded: no ctrl.sys');\n"
      << "  end\n"
      << "end\n"
      << "if exist('ss', 'file') || exist('ss', 'builtin')\n"
      << "  ctrl.sys = ss(ctrl.A_cl, ctrl.B_cl, ctrl.C_cl, ctrl.D_cl);  % needs the control "
         "package/toolbox\n"
      << "end\n";
  return out.str();
}

std::string controller_to_python(const json& controller) {
  std::ostringstream out = script_start(controller, "#");
  out << "# ctrl[<matrix>] numpy arrays (names[<matrix>] their rows and columns), meta, weights,\n"
      << "# step_info, margins, conventions as in the JSON export (None where it has null).\n"
      << "import numpy as np\n\nctrl = {}\nnames = {}\n";
  const json& matrices = controller.at("matrices");
  for (const auto& [name, m] : matrices.items()) {
    if (matrices.contains(name + "_matlab"))
      out << "# " << name << ": integrators x_i' = y - r; " << name
          << "_matlab is the same gain in MATLAB's lqi sign (x_i' = r - y)\n";
    out << "ctrl[\"" << name << "\"] = np.array([";
    const auto& values = m.at("values");
    for (std::size_t i = 0; i < values.size(); ++i) {
      out << (i ? ",\n    [" : "[");
      write_numbers(out, values[i], ", ");
      out << "]";
    }
    out << "], dtype=float)\n";
    out << "names[\"" << name << "\"] = {\"rows\": " << m.at("rows").dump()
        << ", \"columns\": " << m.at("columns").dump() << "}\n";
  }
  json meta = json::object();
  for (const auto& [key, value] : controller.items()) {
    if (key == "matrices") continue;
    if (value.is_structured())
      out << key << " = " << python_value(value) << "\n";
    else
      meta[key] = value;
  }
  // The same names in every snippet, empty where the block has no such part.
  for (const auto& [key, empty] : {std::pair{"weights", "{}"}, std::pair{"step_info", "[]"},
                                   std::pair{"margins", "[]"}, std::pair{"conventions", "{}"}})
    if (!controller.contains(key)) out << key << " = " << empty << "\n";
  out << "meta = " << python_value(meta) << "\n"
      << "dt = meta[\"dt\"]\n"
      << "try:\n"
      << "    import control  # python-control, optional\n"
      << "    sys_cl = control.ss(ctrl[\"A_cl\"], ctrl[\"B_cl\"], ctrl[\"C_cl\"], ctrl[\"D_cl\"])\n"
      << "except ImportError:\n"
      << "    sys_cl = None\n";
  return out.str();
}

}  // namespace optbench::control
