#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace optbench {
// optbench version, git commit, compiler and build type, as recorded in every
// result file.
std::string version_string();
nlohmann::json build_info();
}  // namespace optbench
