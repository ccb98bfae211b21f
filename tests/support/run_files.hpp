#pragma once
// Scratch results directories of the harness tests, and the run files in one
// without what may differ between two executions of the same suite, so that
// two directories can be compared with ==.
#include <filesystem>
#include <map>
#include <string>
#include <system_error>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/text_file.hpp"

namespace optbench::testing {

// A directory NAME under the system's temporary directory: removed (with what
// an earlier test left there) when made, and again when it goes out of scope,
// also when a failed assertion ends the test early.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / name) {
    std::filesystem::remove_all(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  operator const std::filesystem::path&() const { return path_; }  // NOLINT: used as a path
  std::filesystem::path operator/(const std::filesystem::path& child) const {
    return path_ / child;
  }
  [[nodiscard]] std::string string() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// What a run file may differ in between two executions of one suite: its wall
// time always; its `execution` block (host, rank, shard) when the executions
// were different processes.
enum class Volatile { wall_time, wall_time_and_execution };

// The run file at PATH without its volatile fields.
inline nlohmann::json comparable_run_file(const std::filesystem::path& path,
                                          Volatile drop = Volatile::wall_time) {
  nlohmann::json j = nlohmann::json::parse(read_text(path));
  if (j.contains("result")) j["result"].erase("wall_seconds");
  if (drop == Volatile::wall_time_and_execution) j.erase("execution");
  return j;
}

// Every run file under DIR/runs (none when it has no runs/ yet), keyed by its
// path relative to DIR; a file there that is not a .json run file fails the
// test.
inline std::map<std::string, nlohmann::json> run_files(const std::filesystem::path& dir,
                                                       Volatile drop = Volatile::wall_time) {
  std::map<std::string, nlohmann::json> out;
  if (!std::filesystem::exists(dir / "runs")) return out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "runs")) {
    if (!entry.is_regular_file()) continue;
    EXPECT_EQ(entry.path().extension(), ".json") << "stray file " << entry.path();
    out[std::filesystem::relative(entry.path(), dir).string()] =
        comparable_run_file(entry.path(), drop);
  }
  return out;
}

}  // namespace optbench::testing
