# Layer 4: registries' users, suites, runner, logs, statistics, reports and
# the `optbench` command line. The only layer that reads or writes files.
add_library(optbench_harness STATIC
  version.cpp
  json_io.cpp
  list_command.cpp
  optimize_command.cpp
  evaluate_command.cpp
  sysid_command.cpp
  suite.cpp
  convergence.cpp
  atomic_file.cpp
  run_record.cpp
  runner.cpp
  run_command.cpp
  stats.cpp
  report.cpp
  report_command.cpp
  paper_common.cpp
  robustness_command.cpp
  paper_command.cpp)
target_compile_definitions(optbench_harness PRIVATE
  OPTBENCH_VERSION="${PROJECT_VERSION}"
  OPTBENCH_GIT_COMMIT="${OPTBENCH_GIT_COMMIT}"
  OPTBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  OPTBENCH_SIMD_LEVEL="${OPTBENCH_SIMD_LEVEL}")
# The report finds scripts/report.py in the source tree.
target_compile_definitions(optbench_harness PRIVATE OPTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(optbench_harness PUBLIC optbench_heli_flight)
target_link_libraries(optbench_harness PUBLIC optbench_optimizers optbench_problems
  CLI11::CLI11 TBB::tbb PRIVATE optbench_warnings)

add_executable(optbench main.cpp)
target_link_libraries(optbench PRIVATE optbench_harness optbench_warnings)
