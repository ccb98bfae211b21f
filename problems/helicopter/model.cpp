#include "model.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/file_io.hpp"
#include "../../core/json_input.hpp"
#include "../../core/json_reader.hpp"

namespace optbench::heli {

namespace {
int index_of(std::string_view parameter) {
  for (std::size_t i = 0; i < parameter_names.size(); ++i)
    if (parameter_names[i] == parameter) return static_cast<int>(i);
  return -1;
}
std::string known_names() {
  std::string out;
  for (auto n : parameter_names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}
}  // namespace

double Model::get(std::string_view parameter) const {
  const int i = index_of(parameter);
  if (i < 0) throw ConfigError("unknown model parameter '" + std::string(parameter) + "'");
  return values[static_cast<std::size_t>(i)];
}

void Model::set(std::string_view parameter, double value) {
  const int i = index_of(parameter);
  if (i < 0) throw ConfigError("unknown model parameter '" + std::string(parameter) + "'");
  values[static_cast<std::size_t>(i)] = value;
}

namespace {

// Where an identified parameter stands in A or B of eq. (1) (DEFINITION.md
// section 1): entry (row, column) = the parameter's value.
struct Placement {
  int row, column;
  std::string_view parameter;
};

constexpr Placement a_placements[] = {
    {u, u, "X_u"}, {v, v, "Y_v"},   {w, w, "Z_w"},     {w, a_s, "Z_a"},   {w, b_s, "Z_b"},
    {w, r, "Z_r"}, {q, u, "M_u"},   {q, v, "M_v"},     {q, a_s, "M_a"},   {p, u, "L_u"},
    {p, v, "L_v"}, {p, b_s, "L_b"}, {a_s, b_s, "A_b"}, {b_s, a_s, "B_a"}, {r, v, "N_v"},
    {r, p, "N_p"}, {r, r, "N_r"}};

constexpr Placement b_placements[] = {{w, col, "Z_col"},   {a_s, lat, "A_lat"}, {a_s, lon, "A_lon"},
                                      {b_s, lat, "B_lat"}, {b_s, lon, "B_lon"}, {r, col, "N_col"},
                                      {r, ped, "N_ped"}};

}  // namespace

Model::StateMatrix Model::a_matrix() const {
  const auto g = gravity;
  StateMatrix a = StateMatrix::Zero();
  for (const Placement& e : a_placements) a(e.row, e.column) = get(e.parameter);
  a(u, theta) = -g;
  a(u, a_s) = -g;
  a(v, phi) = g;
  a(v, b_s) = g;
  a(theta, q) = 1.0;
  a(phi, p) = 1.0;
  // The paper's printed 1 in the q column of the q-dot and p-dot rows is read
  // as a typesetting error (DEFINITION.md section 1): those entries stay 0.
  a(a_s, q) = -1.0;
  a(a_s, a_s) = -1.0 / get("tau");
  a(b_s, p) = -1.0;
  a(b_s, b_s) = -1.0 / get("tau");
  a(psi, r) = 1.0;
  return a;
}

Model::InputMatrix Model::b_matrix() const {
  InputMatrix b = InputMatrix::Zero();
  for (const Placement& e : b_placements) b(e.row, e.column) = get(e.parameter);
  return b;
}

std::string_view parameter_unit(std::string_view parameter) {
  // Stability derivatives in SI (DEFINITION.md section 1); stick inputs are normalised.
  static const std::pair<std::string_view, std::string_view> units[] = {
      {"X_u", "1/s"},
      {"Y_v", "1/s"},
      {"Z_w", "1/s"},
      {"Z_a", "m/(s^2 rad)"},
      {"Z_b", "m/(s^2 rad)"},
      {"Z_r", "m/(s rad)"},
      {"M_u", "rad/(m s)"},
      {"M_v", "rad/(m s)"},
      {"M_a", "1/s^2"},
      {"L_u", "rad/(m s)"},
      {"L_v", "rad/(m s)"},
      {"L_b", "1/s^2"},
      {"tau", "s"},
      {"A_b", "1/s"},
      {"B_a", "1/s"},
      {"N_v", "rad/(m s)"},
      {"N_p", "1/s"},
      {"N_r", "1/s"},
      {"Z_col", "m/s^2 per stick unit"},
      {"A_lat", "rad/s per stick unit"},
      {"A_lon", "rad/s per stick unit"},
      {"B_lat", "rad/s per stick unit"},
      {"B_lon", "rad/s per stick unit"},
      {"N_col", "rad/s^2 per stick unit"},
      {"N_ped", "rad/s^2 per stick unit"}};
  for (const auto& [name, unit] : units)
    if (name == parameter) return unit;
  return "";
}

Model mettler_r50() {
  Model m;
  m.name = "Yamaha R-50 hover (Mettler, Tischler & Kanade 2002), reduced to eq. (1)";
  m.source =
      "B. Mettler, M. B. Tischler, T. Kanade, 'System identification modeling of a "
      "small-scale unmanned rotorcraft for flight control design', J. American Helicopter "
      "Society 47(1), 2002; values from a re-typed copy of the source table, not the journal "
      "page itself";
  m.notes =
      "Converted to SI (per ft/s -> per m/s: /0.3048; ft/s^2 -> m/s^2: *0.3048) and from "
      "Mettler's tau*a_dot form to the paper's (A_b = Ab/tau, likewise B_a, A_lat, A_lon, "
      "B_lat, B_lon); yaw-gyro and stabiliser-bar states dropped. Table as given in "
      "problems/helicopter/DEFINITION.md, section 1.";
  const std::array<double, 25> values = {
      -0.05046,  -0.1539,  -0.6141, -2.97119, -39.9898, 0.283555, -0.184088, -0.191929, 82.57,
      -0.471457, 0.469816, 166.1,   0.04631,  -4.08551, 7.94861,  0.994521,  -3.525,    -4.129,
      -13.972,   0.675232, -2.168,  3.01879,  0.297992, -3.329,   33.07};
  m.values = values;
  return m;
}

Model model_from_json(const nlohmann::json& json_document, const std::string& origin) {
  const JsonReader document(json_document, origin, "model");
  document.only_keys({"format", "name", "source", "notes", "parameters"});
  if (const auto f = document.find("format"))
    if (!f->value().is_string() || f->value().get<std::string>() != "optbench-helicopter-model/1")
      f->fail(" = " + f->shown() + " is not \"optbench-helicopter-model/1\"");
  Model m;
  if (const auto v = document.find("name")) m.name = v->string();
  if (const auto v = document.find("source")) m.source = v->string();
  if (const auto v = document.find("notes")) m.notes = v->string();
  const JsonReader params = document.at("parameters").object();
  for (const auto& [key, value] : params.members())
    if (index_of(key) < 0)
      params.fail(": unknown parameter '" + shorten_for_message(key) +
                  "' (known: " + known_names() + ")");
  for (auto name : parameter_names) {
    const JsonReader entry = params.at(std::string(name));
    JsonReader number = entry;
    if (entry.value().is_object()) {
      entry.only_keys({"value", "unit", "note"});
      // A unit, when given, must be the one the model is defined in: a value
      // in deg/s or ft where rad/s or m is meant is refused, not misread.
      if (const auto unit = entry.find("unit")) {
        const std::string_view expected = parameter_unit(name);
        if (!unit->value().is_string() || unit->value().get_ref<const std::string&>() != expected)
          unit->fail(" = " + unit->shown() + ", expected \"" + std::string(expected) + "\"");
      }
      number = entry.at("value");
    }
    m.set(name, number.finite_number());
  }
  if (!(m.get("tau") > 0.0))
    params.at("tau").fail(" = " + std::to_string(m.get("tau")) +
                          " must be positive (rotor time constant)");
  return m;
}

nlohmann::json model_to_json(const Model& model) {
  nlohmann::json params = nlohmann::json::object();
  for (std::size_t i = 0; i < parameter_names.size(); ++i) {
    const std::string key(parameter_names[i]);
    params[key] = {{"value", model.values[i]},
                   {"unit", std::string(parameter_unit(parameter_names[i]))}};
  }
  return {{"format", "optbench-helicopter-model/1"},
          {"name", model.name},
          {"source", model.source},
          {"notes", model.notes},
          {"parameters", params}};
}

Model load_model_file(const std::string& path) {
  // Within the limits of every outside JSON (core/json_input.hpp): nesting
  // depth (deep nesting is an error, not a crash), size (/dev/zero is an
  // error, not an endless read) and duplicate keys.
  const std::string field = "model file '" + shorten_for_message(path, 200) + "'";
  return model_from_json(parse_json_text(field, read_text_file(field, path)), field);
}

void save_model_file(const Model& model, const std::string& path) {
  write_file_atomically(path, model_to_json(model).dump(2) + "\n");
}

Model load_model_or_default(const std::string& path) {
  return path.empty() ? mettler_r50() : load_model_file(path);
}

}  // namespace optbench::heli
