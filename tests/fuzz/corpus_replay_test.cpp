// Replays every kept fuzz input (tests/fuzz/corpus/<target>/*) through the
// same entry the fuzzer drives, in the ordinary build, so CI keeps checking
// the interesting inputs found so far (and the sanitizer build checks them
// under ASan/UBSan).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_entries.hpp"

namespace optbench::fuzz {
namespace {

namespace fs = std::filesystem;

fs::path corpus_root() {
  const char* source = std::getenv("OPTBENCH_SOURCE_DIR");
  return fs::path(source ? source : OPTBENCH_SOURCE_DIR_DEFAULT) / "tests" / "fuzz" / "corpus";
}

class Corpus : public ::testing::TestWithParam<Target> {};

TEST_P(Corpus, EveryKeptInputParsesOrIsAConfigError) {
  const Target target = GetParam();
  const fs::path dir = corpus_root() / target.name;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 5u) << "corpus " << dir << " is (nearly) empty";
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string bytes = buffer.str();
    try {
      target.entry(bytes);
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": escaped with " << e.what();
    } catch (...) {
      ADD_FAILURE() << file << ": escaped with a non-standard exception";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, Corpus, ::testing::ValuesIn(targets()),
                         [](const ::testing::TestParamInfo<Target>& param) {
                           return std::string(param.param.name);
                         });

}  // namespace
}  // namespace optbench::fuzz
