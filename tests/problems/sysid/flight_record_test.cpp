// The flight-record CSV reader: round trip, and faults reported with line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "../../../core/errors.hpp"
#include "../../../problems/sysid/flight_record.hpp"

using optbench::ConfigError;
using namespace optbench::sysid;

namespace {
const std::string header = "time,col,lat,lon,ped,u,v,w,phi,theta,psi,p,q,r\n";
std::string row(double t, double value = 0.5) {
  std::ostringstream s;
  s << std::fixed << t;
  for (int i = 0; i < 13; ++i) s << ',' << (value + i);
  s << '\n';
  return s.str();
}
std::string good_rows() {
  std::string s;
  for (int k = 0; k < 6; ++k) s += row(0.02 * k);
  return s;
}
std::string message_of(const std::string& text) {
  try {
    (void)parse_flight_record(text, "f.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(FlightRecord, ParsesCommentsHeaderAndRows) {
  const auto r = parse_flight_record(
      std::string("# optbench-flight-record/1\n# a note\n").append(header).append(good_rows()),
      "f.csv");
  EXPECT_EQ(r.samples(), 6);
  EXPECT_EQ(r.comments.size(), 2u);
  EXPECT_DOUBLE_EQ(r.inputs(2, 0), 0.5);     // col
  EXPECT_DOUBLE_EQ(r.outputs(2, mr), 12.5);  // r is the 13th value
  EXPECT_NEAR(r.uniform_step(), 0.02, 1e-12);
}

TEST(FlightRecord, RoundTripThroughFile) {
  auto r = parse_flight_record(header + good_rows(), "f.csv");
  r.outputs(3, mphi) = 0.1234567890123456789;
  const auto path =
      (std::filesystem::temp_directory_path() / "optbench_sysid_roundtrip.csv").string();
  write_flight_record(r, path);
  const auto back = read_flight_record(path);
  EXPECT_EQ(back.outputs, r.outputs);
  EXPECT_EQ(back.inputs, r.inputs);
  EXPECT_EQ(back.time, r.time);
  std::filesystem::remove(path);
}

TEST(FlightRecord, FaultsNameLineAndColumn) {
  // Line 3 is the second data row; "abc" starts at column 1 of the lat field.
  std::string text =
      header + row(0.0) + "0.02,0.5,abc,2.5,3.5,4.5,5.5,6.5,7.5,8.5,9.5,10.5,11.5,12.5\n";
  EXPECT_NE(message_of(text).find("f.csv:3:10: lat = 'abc' is not a number"), std::string::npos)
      << message_of(text);
  text = header + row(0.0) + "0.02,1,2\n";
  EXPECT_NE(message_of(text).find("f.csv:3:1: row has 3 columns, expected 14"), std::string::npos)
      << message_of(text);
  text = header + row(0.0) + row(0.04) + row(0.04);
  EXPECT_NE(message_of(text).find("f.csv:4:1: time = 0.040000 does not increase"),
            std::string::npos)
      << message_of(text);
  text = header + row(0.0) + "0.02,0.5,1.5,2.5,3.5,inf,5.5,6.5,7.5,8.5,9.5,10.5,11.5,12.5\n";
  EXPECT_NE(message_of(text).find("f.csv:3:22: u = 'inf' is not finite"), std::string::npos)
      << message_of(text);
  text = header + row(0.0) + "0.02,0.5,1.5,2.5,3.5,nan,5.5,6.5,7.5,8.5,9.5,10.5,11.5,12.5\n";
  EXPECT_NE(message_of(text).find("u = 'nan' is not finite"), std::string::npos)
      << message_of(text);
  text = std::string("time,col,lat,lon,ped,u,v,w,theta,phi,psi,p,q,r\n").append(good_rows());
  EXPECT_NE(message_of(text).find("f.csv:1:28: header column 9 is 'theta', expected 'phi'"),
            std::string::npos)
      << message_of(text);
  EXPECT_NE(message_of(header + row(0) + row(1)).find("2 data rows"), std::string::npos);
  EXPECT_NE(message_of("").find("no header"), std::string::npos);
}

TEST(FlightRecord, NonUniformStepRejectedForIdentification) {
  auto r =
      parse_flight_record(header + row(0) + row(0.02) + row(0.04) + row(0.07) + row(0.09), "f.csv");
  EXPECT_THROW((void)r.uniform_step(), ConfigError);
}

TEST(FlightRecord, ResolveRejectsMissing) {
  EXPECT_THROW((void)resolve_record_paths(""), ConfigError);
  EXPECT_THROW((void)resolve_record_paths("/nonexistent/optbench/x.csv"), ConfigError);
}

namespace optbench::sysid {
TEST(FlightRecord, MagicLineVersionIsChecked) {
  const std::string head = "# optbench-flight-record/2\n";
  try {
    (void)parse_flight_record(head + header + good_rows(), "f.csv");
    ADD_FAILURE() << "accepted a record of format version 2";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("optbench-flight-record/1"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      (void)parse_flight_record("# optbench-flight-recordX\n" + header + good_rows(), "f.csv"),
      ConfigError);
}
}  // namespace optbench::sysid

// Rows are read in blocks of 8192: a record spanning several blocks keeps
// every row, in order, across the block boundaries.
TEST(FlightRecord, LongRecordAcrossReadBlocks) {
  std::string text = header;
  const int n = 20000;
  for (int k = 0; k < n; ++k) text += row(0.01 * k, static_cast<double>(k));
  const auto r = parse_flight_record(text, "long.csv");
  ASSERT_EQ(r.samples(), n);
  for (int k : {0, 8191, 8192, 8193, 16383, 16384, n - 1}) {
    EXPECT_NEAR(r.time(k), 0.01 * k, 1e-9) << k;
    EXPECT_EQ(r.inputs(k, 0), static_cast<double>(k)) << k;
    EXPECT_EQ(r.outputs(k, mr), static_cast<double>(k) + 12.0) << k;
  }
  // A time that does not increase is still found after a block boundary.
  std::string bad = header;
  for (int k = 0; k < 9000; ++k) bad += row(0.01 * (k == 8500 ? 8498 : k));
  EXPECT_NE(message_of(bad).find("does not increase"), std::string::npos) << message_of(bad);
}
