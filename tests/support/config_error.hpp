#pragma once
// The message of the ConfigError a call throws, for tests that check what a
// bad input is told.
#include <functional>
#include <string>

#include "../../core/errors.hpp"

namespace optbench::testing {

// What `f` throws as a ConfigError, or "(no ConfigError)" when it returns.
inline std::string config_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

}  // namespace optbench::testing
