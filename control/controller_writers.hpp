#pragma once
// A controller block (format "optbench-controller/1", controller_json.hpp) as
// a MATLAB/Octave script or a Python snippet with the same content: every
// matrix, weights, step_info, margins and conventions (numbers with 17
// significant digits, so the round trip is exact; JSON null is [] in MATLAB,
// None in Python). One pair of writers for every control problem's block.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace optbench::control {

// The block as a MATLAB/Octave script (struct ctrl: ctrl.K_x, ...,
// ctrl.weights, ctrl.step_info(k), ctrl.margins(k), ctrl.conventions, and
// ctrl.sys = ss() of the closed loop when the control package/toolbox is
// present; Octave's is loaded with `pkg load control`) or a Python snippet
// (numpy arrays in the dict ctrl; weights, step_info, margins, conventions,
// meta as Python values; python-control StateSpace sys_cl when importable).
// Throws ConfigError for a value with no MATLAB form.
std::string controller_to_matlab(const nlohmann::json& controller);
std::string controller_to_python(const nlohmann::json& controller);

}  // namespace optbench::control
