#include "flight_record.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "../../core/errors.hpp"
#include "../../core/file_io.hpp"

namespace optbench::sysid {

namespace {

constexpr std::string_view format_tag = "optbench-flight-record/1";

// Column names in file order (time, input_columns, measured_columns).
constexpr std::array<std::string_view, 14> file_columns = {
    "time", "col", "lat", "lon", "ped", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r"};
static_assert(file_columns.size() == 1 + input_columns.size() + measured_columns.size());

std::string joined_header() {
  std::string out;
  for (auto n : file_columns) {
    if (!out.empty()) out += ',';
    out.append(n.data(), n.size());
  }
  return out;
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

// Splits on commas, remembering the 1-based character column of each field.
struct Field {
  std::string text;
  std::size_t column;
};
std::vector<Field> split_fields(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    out.push_back({trim(std::string_view(line).substr(start, end - start)), start + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

double FlightRecord::uniform_step() const {
  const Eigen::Index n = samples();
  if (n < 2) throw ConfigError(origin + ": a record needs at least 2 samples");
  const double step = (time(n - 1) - time(0)) / static_cast<double>(n - 1);
  for (Eigen::Index k = 1; k < n; ++k) {
    const double dk = time(k) - time(k - 1);
    if (std::abs(dk - step) > 1e-6) {
      std::ostringstream msg;
      msg << origin << ": sampling step at sample " << k << " is " << dk
          << " s, not the record's mean step " << step
          << " s; identification needs a uniformly sampled record";
      throw ConfigError(msg.str());
    }
  }
  return step;
}

namespace {
// Parses line by line from a stream, so reading a file never holds its text
// (a 10^6-row record with 17-digit values is about 250 MB of text).
FlightRecord parse_flight_stream(std::istream& in, const std::string& origin) {
  FlightRecord record;
  record.origin = origin;
  const auto& names = file_columns;
  // Rows in fixed-size blocks (no doubling growth that would hold up to
  // twice the record): each block is freed as soon as it is copied into the
  // column-major matrices, so reading peaks near one copy of the data,
  // 14 doubles (112 B) per row, instead of about three.
  using Row = std::array<double, 14>;
  constexpr std::size_t block_rows = 8192;  // 896 KiB: its own mmap, returned when freed
  std::vector<std::vector<Row>> blocks;
  std::size_t row_count = 0;
  Row previous{};
  std::string line;
  std::size_t line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string stripped = trim(line);
    if (stripped.empty()) continue;
    auto where = [&](std::size_t column) {
      return origin + ":" + std::to_string(line_number) + ":" + std::to_string(column) + ": ";
    };
    if (stripped[0] == '#') {
      const std::string comment = trim(std::string_view(stripped).substr(1));
      // The magic line names the format and its version: another version
      // (or a garbled tag) is refused, not guessed at.
      if (comment.rfind("optbench-flight-record", 0) == 0 && comment != format_tag)
        throw ConfigError(where(1) + "format line '" + comment.substr(0, 80) + "', expected '" +
                          std::string(format_tag) + "'");
      record.comments.push_back(comment);
      continue;
    }
    const auto fields = split_fields(line);
    if (!header_seen) {
      const std::string expected = joined_header();
      if (fields.size() != names.size())
        throw ConfigError(where(1) + "header has " + std::to_string(fields.size()) +
                          " columns, expected the " + std::to_string(names.size()) + " of '" +
                          expected + "'");
      for (std::size_t c = 0; c < names.size(); ++c)
        if (fields[c].text != names[c])
          throw ConfigError(where(fields[c].column) + "header column " + std::to_string(c + 1) +
                            " is '" + fields[c].text + "', expected '" + std::string(names[c]) +
                            "' (header: '" + expected + "')");
      header_seen = true;
      continue;
    }
    if (fields.size() != names.size())
      throw ConfigError(where(1) + "row has " + std::to_string(fields.size()) +
                        " columns, expected " + std::to_string(names.size()));
    std::array<double, 14> row{};
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string& f = fields[c].text;
      char* end = nullptr;
      errno = 0;
      const double value = f.empty() ? 0.0 : std::strtod(f.c_str(), &end);
      if (f.empty() || end != f.c_str() + f.size())
        throw ConfigError(where(fields[c].column) + std::string(names[c]) + " = '" + f +
                          "' is not a number");
      if (!std::isfinite(value))
        throw ConfigError(where(fields[c].column) + std::string(names[c]) + " = '" + f +
                          "' is not finite");
      row[c] = value;
    }
    if (row_count > 0 && !(row[0] > previous[0])) {
      std::ostringstream msg;
      msg << where(fields[0].column) << "time = " << fields[0].text
          << " does not increase (previous row: " << previous[0] << ")";
      throw ConfigError(msg.str());
    }
    if (blocks.empty() || blocks.back().size() == block_rows) {
      blocks.emplace_back();
      blocks.back().reserve(block_rows);
    }
    blocks.back().push_back(row);
    previous = row;
    ++row_count;
  }
  if (!header_seen) throw ConfigError(origin + ": no header line (expected 'time,col,...')");
  if (row_count < 5)
    throw ConfigError(origin + ": " + std::to_string(row_count) +
                      " data rows; a record needs at least 5");
  const auto n = static_cast<Eigen::Index>(row_count);
  record.time.resize(n);
  record.inputs.resize(n, 4);
  record.outputs.resize(n, measured_count);
  Eigen::Index k = 0;
  for (auto& block : blocks) {
    for (const Row& row : block) {
      record.time(k) = row[0];
      for (int c = 0; c < 4; ++c) record.inputs(k, c) = row[static_cast<std::size_t>(1 + c)];
      for (int c = 0; c < measured_count; ++c)
        record.outputs(k, c) = row[static_cast<std::size_t>(5 + c)];
      ++k;
    }
    std::vector<Row>().swap(block);
  }
  return record;
}

}  // namespace

FlightRecord parse_flight_record(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  return parse_flight_stream(in, origin);
}

FlightRecord read_flight_record(const std::string& path) {
  check_readable_kind("flight record", path);  // a FIFO without a writer would block the open
  std::ifstream in(path);
  if (!in) throw ConfigError("flight record '" + path + "' cannot be opened");
  return parse_flight_stream(in, path);
}

void write_flight_record(const FlightRecord& record, const std::string& path) {
  TextFile out(path);
  out << "# " << format_tag << "\n";
  for (const auto& c : record.comments) out << "# " << c << "\n";
  out << joined_header() << "\n";
  out << std::setprecision(17);
  for (Eigen::Index k = 0; k < record.samples(); ++k) {
    out << record.time(k);
    for (int c = 0; c < 4; ++c) out << ',' << record.inputs(k, c);
    for (int c = 0; c < measured_count; ++c) out << ',' << record.outputs(k, c);
    out << '\n';
  }
  out.commit();
}

std::vector<std::string> resolve_record_paths(const std::string& spec) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  if (spec.empty()) throw ConfigError("records: empty (give a directory or a list of files)");
  std::error_code ec;
  if (fs::is_directory(spec, ec)) {
    for (const auto& entry : fs::directory_iterator(spec))
      if (entry.is_regular_file() && entry.path().extension() == ".csv")
        paths.push_back(entry.path().string());
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) throw ConfigError("records: directory '" + spec + "' holds no *.csv file");
    return paths;
  }
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::size_t end = comma == std::string::npos ? spec.size() : comma;
    const std::string item = trim(std::string_view(spec).substr(start, end - start));
    if (item.empty()) throw ConfigError("records: empty file name in '" + spec + "'");
    if (!fs::is_regular_file(item, ec))
      throw ConfigError("records: '" + item + "' is neither a directory nor a file");
    paths.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return paths;
}

std::vector<FlightRecord> read_flight_records(const std::string& spec) {
  std::vector<FlightRecord> out;
  for (const auto& p : resolve_record_paths(spec)) out.push_back(read_flight_record(p));
  return out;
}

}  // namespace optbench::sysid
