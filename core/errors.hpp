#pragma once
#include <stdexcept>
#include <string>

namespace optbench {

// Bad user input: unknown name, malformed or out-of-range configuration.
// The message always names the offending field and value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A numerical method could not produce a trustworthy answer (e.g. a Riccati
// equation without a stabilising solution). Problems turn it into a penalty.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run cannot go on (an external objective that cannot be started, or
// keeps failing): not a penalised candidate. The evaluator lets it through,
// so the run ends with this error (a failed run, a non-zero exit status).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace optbench
