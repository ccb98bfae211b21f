#pragma once
// Flight records: what a hover flight log holds for identification, and its
// CSV file format "optbench-flight-record/1" (see README.md in this folder).
//
//   # optbench-flight-record/1            <- optional comment lines start with '#'
//   time,col,lat,lon,ped,u,v,w,phi,theta,psi,p,q,r
//   0.00,0.0012,-0.0031,...
//
// time in s (strictly increasing, uniform step for identification), the four
// pilot inputs in normalised stick units (deviation from hover trim), body
// velocities u v w in m/s, Euler angles phi theta psi in rad and body rates
// p q r in rad/s, all as deviations from the hover trim point.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace optbench::sysid {

// Column order of the file after `time`.
inline constexpr std::array<std::string_view, 4> input_columns = {"col", "lat", "lon", "ped"};
enum Measured : int { mu = 0, mv, mw, mphi, mtheta, mpsi, mp, mq, mr, measured_count };
inline constexpr std::array<std::string_view, 9> measured_columns = {
    "u", "v", "w", "phi", "theta", "psi", "p", "q", "r"};

struct FlightRecord {
  std::string origin;                 // file name (or a description), for messages
  Eigen::VectorXd time;               // N samples
  Eigen::MatrixXd inputs;             // N x 4, input_columns order
  Eigen::MatrixXd outputs;            // N x 9, measured_columns order
  std::vector<std::string> comments;  // '#' lines, without the '#'

  [[nodiscard]] Eigen::Index samples() const { return time.size(); }
  // Mean sampling step; ConfigError if the steps differ by more than 1e-6 s
  // (identification discretises once per record).
  [[nodiscard]] double uniform_step() const;
};

// Parses CSV text; ConfigError "<origin>:<line>:<column>: ..." on the first
// fault (bad header, wrong column count, non-number, non-finite, time not
// strictly increasing, fewer than 5 rows).
FlightRecord parse_flight_record(const std::string& text, const std::string& origin);
FlightRecord read_flight_record(const std::string& path);
void write_flight_record(const FlightRecord& record, const std::string& path);

// `spec` is a directory (all *.csv in it, sorted by name) or a comma-separated
// list of files; ConfigError if it names nothing readable.
std::vector<std::string> resolve_record_paths(const std::string& spec);
std::vector<FlightRecord> read_flight_records(const std::string& spec);

}  // namespace optbench::sysid
