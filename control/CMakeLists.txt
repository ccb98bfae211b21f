# Layer 2: numerics. The control toolkit: Riccati, LQR/LQI, Kalman, ZOH,
# singular values and the fixed-size kernels. Knows Eigen, core/errors and
# nlohmann-json (controller_json, controller_writers: the controller block's
# JSON, MATLAB and Python forms) only.
add_library(optbench_control STATIC control.cpp margins.cpp step_info.cpp controller_json.cpp
  controller_writers.cpp dispatch.cpp)
add_library(optbench::control ALIAS optbench_control)
target_link_libraries(optbench_control PUBLIC optbench_core PRIVATE $<BUILD_INTERFACE:optbench_warnings>)
# The dynamic-size instantiations of the kernels (kernels.hpp): a
# translation unit of its own, compiled beside the unity batch of the rest.
# Split into four files by kernel (Riccati, Lyapunov, expm, eigenvalues and
# singular values) the four took about a quarter more compile time in all than
# the one file at the same machine load (results/build.md): one file.
set_source_files_properties(control.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Without the precompiled header (and so outside the unity batch): compiled
# with it, GCC 12 inlines libstdc++'s std::string operator+ of
# `"u" + std::to_string(i)` differently and reports a false positive from
# inside it (-Wstringop-overflow, or -Warray-bounds once that is off: the
# impossible 2^63-byte sizes of the -Wrestrict false positives switched off in
# the top-level CMakeLists.txt).
set_source_files_properties(controller_json.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  SKIP_UNITY_BUILD_INCLUSION ON)
# The MATLAB/Python writers: outside the unity batch, so the batch of
# margins.cpp and step_info.cpp (and with it GCC's inlining and fused
# multiply-adds there, hence the margins' last bits) is what it is without them.
set_source_files_properties(controller_writers.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The run-time dispatched kernels (dispatch.hpp): target-attributed
# intrinsics only, no Eigen, so outside the unity batch and the precompiled
# header.
set_source_files_properties(dispatch.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  SKIP_UNITY_BUILD_INCLUSION ON)
