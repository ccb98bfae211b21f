#pragma once
// The exported controller scripts read back into the JSON block they were
// written from (control/controller_writers.hpp), so a test can
// compare every format with the JSON: `matlab_export_content` parses the
// MATLAB/Octave text (Octave itself is not needed), `python_export_content`
// runs the Python snippet with a python3 that has numpy and prints what it
// defines. Depends on GoogleTest and nlohmann_json.
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace optbench::testing {

namespace detail {

// Recursive descent over the values the MATLAB writer emits: numbers (NaN,
// Inf), 'strings' with '' escapes, [rows; of numbers], {cells}, true/false.
class MatlabValueParser {
 public:
  MatlabValueParser(const std::string& text, std::size_t pos) : t_(text), p_(pos) {}
  std::size_t position() const { return p_; }

  // Brackets give an array of rows (each an array); [] gives null.
  nlohmann::json value() {
    skip_blanks();
    if (p_ >= t_.size()) throw std::runtime_error("value expected at end of text");
    const char c = t_[p_];
    if (c == '\'') return string_value();
    if (c == '[') return matrix();
    if (c == '{') {
      ++p_;
      nlohmann::json cells = nlohmann::json::array();
      skip_blanks();
      while (t_[p_] != '}') {
        cells.push_back(value());
        skip_blanks();
        if (t_[p_] == ',') ++p_;
        skip_blanks();
      }
      ++p_;
      return cells;
    }
    return scalar();
  }

 private:
  void skip_blanks() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\n')) ++p_;
  }
  nlohmann::json string_value() {
    std::string s;
    for (++p_;; ++p_) {
      if (p_ >= t_.size()) throw std::runtime_error("unterminated string");
      if (t_[p_] == '\'') {
        if (p_ + 1 < t_.size() && t_[p_ + 1] == '\'') {
          s += '\'';
          ++p_;
          continue;
        }
        ++p_;
        return s;
      }
      s += t_[p_];
    }
  }
  nlohmann::json scalar() {
    const std::size_t start = p_;
    while (p_ < t_.size() && std::string(" \n;,]}").find(t_[p_]) == std::string::npos) ++p_;
    const std::string token = t_.substr(start, p_ - start);
    if (token == "true") return true;
    if (token == "false") return false;
    if (token == "NaN") return nullptr;
    std::size_t used = 0;
    const double v = std::stod(token, &used);
    if (used != token.size()) throw std::runtime_error("bad number '" + token + "'");
    return v;
  }
  nlohmann::json matrix() {
    ++p_;
    nlohmann::json rows = nlohmann::json::array(), row = nlohmann::json::array();
    for (;;) {
      skip_blanks();
      if (t_[p_] == ']') {
        ++p_;
        if (!row.empty()) rows.push_back(row);
        return rows.empty() ? nlohmann::json(nullptr) : rows;
      }
      if (t_[p_] == ';') {
        ++p_;
        rows.push_back(row);
        row = nlohmann::json::array();
        continue;
      }
      row.push_back(scalar());
    }
  }

  const std::string& t_;
  std::size_t p_;
};

// Sets `path` (a.b(2).c, 1-based struct-array indices) in `root`.
inline void assign(nlohmann::json& root, const std::string& path, nlohmann::json value) {
  nlohmann::json* node = &root;
  std::size_t i = 0;
  while (i < path.size()) {
    std::size_t end = path.find_first_of(".(", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    node = &(*node)[key];
    if (end == std::string::npos) break;
    if (path[end] == '(') {
      const std::size_t close = path.find(')', end);
      const auto index =
          static_cast<std::size_t>(std::stoul(path.substr(end + 1, close - end - 1)));
      if (!node->is_array()) *node = nlohmann::json::array();
      while (node->size() < index) node->push_back(nlohmann::json::object());
      node = &(*node)[index - 1];
      end = close + 1;
      if (end >= path.size()) break;
    }
    i = end + 1;
  }
  *node = std::move(value);
}

}  // namespace detail

// The controller block a MATLAB/Octave export defines: every `ctrl.PATH =
// VALUE;` statement, with ctrl.<matrix> and ctrl.names.<matrix> joined into
// {"rows", "columns", "values"} under "matrices", the other fields as they
// are (a bracketed non-matrix value is its one row; [] is null). ctrl.f and
// ctrl.sys (a copy of weights.f, the ss object) are left out.
inline nlohmann::json matlab_export_content(const std::string& text) {
  nlohmann::json ctrl = nlohmann::json::object();
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t line_end = text.find('\n', pos);
    if (text.compare(pos, 5, "ctrl.") != 0 || text.compare(pos, 9, "ctrl.sys ") == 0 ||
        text.compare(pos, 7, "ctrl.f ") == 0) {
      pos = line_end == std::string::npos ? text.size() : line_end + 1;
      continue;
    }
    const std::size_t eq = text.find(" = ", pos);
    const std::string path = text.substr(pos + 5, eq - pos - 5);
    detail::MatlabValueParser parser(text, eq + 3);
    detail::assign(ctrl, path, parser.value());
    pos = parser.position();
    if (text.compare(pos, 2, ";\n") != 0)
      throw std::runtime_error("statement for '" + path + "' does not end in ';'");
    pos += 2;
  }
  nlohmann::json out = nlohmann::json::object();
  const nlohmann::json names = ctrl.value("names", nlohmann::json::object());
  for (const auto& [key, v] : ctrl.items()) {
    if (key == "names") continue;
    if (names.contains(key)) {
      out["matrices"][key] = {
          {"rows", names[key]["rows"]}, {"columns", names[key]["columns"]}, {"values", v}};
      continue;
    }
    // Bracketed numbers are rows; a non-matrix field is one row.
    const auto unwrap = [](nlohmann::json& x) {
      if (x.is_array() && x.size() == 1 && x[0].is_array()) x = x[0];
    };
    nlohmann::json field = v;
    unwrap(field);
    const std::function<void(nlohmann::json&)> walk = [&](nlohmann::json& node) {
      if (node.is_object() || (node.is_array() && !node.empty() && node[0].is_object()))
        for (auto& child : node) {
          unwrap(child);
          walk(child);
        }
    };
    walk(field);
    out[key] = field;
  }
  return out;
}

// A python3 that has numpy (the one on PATH, else the system's), or "".
inline std::string python_with_numpy() {
  for (const char* candidate : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(candidate) + " -c 'import numpy' > /dev/null 2>&1").c_str()) == 0)
      return candidate;
  return "";
}

// The controller block a Python export defines (ctrl and names as
// "matrices", meta's entries at the top, weights, step_info, margins,
// conventions), run by `python` and printed as JSON; `stem` names the
// scratch files in GoogleTest's temporary directory.
inline nlohmann::json python_export_content(const std::string& python, const std::string& text,
                                            const std::string& stem) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream py(dir + stem + ".py");
    py << text;
    std::ofstream check(dir + stem + "_check.py");
    check << "import json, sys\nsys.path.insert(0, " << nlohmann::json(dir).dump() << ")\n"
          << "import " << stem << " as c\n"
          << "out = dict(c.meta)\n"
          << "out['matrices'] = {k: {'rows': c.names[k]['rows'], 'columns': c.names[k]['columns'],"
             " 'values': c.ctrl[k].tolist()} for k in c.ctrl}\n"
          << "for k in ('weights', 'step_info', 'margins', 'conventions'):\n"
          << "    if getattr(c, k): out[k] = getattr(c, k)\n"
          << "print(json.dumps(out, allow_nan=False))\n";
  }
  const std::string out_file = dir + stem + ".out";
  const std::string command = python + " " + dir + stem + "_check.py > " + out_file;
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  std::ifstream in(out_file);
  return nlohmann::json::parse(in);
}

}  // namespace optbench::testing
