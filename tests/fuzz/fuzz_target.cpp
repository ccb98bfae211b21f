// libFuzzer entry point; OPTBENCH_FUZZ_ENTRY names the function of
// fuzz_entries.hpp this executable drives (set per target in CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  optbench::fuzz::OPTBENCH_FUZZ_ENTRY(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
