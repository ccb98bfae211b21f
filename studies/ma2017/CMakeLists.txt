# The paper's study (Ma, Wu & Ding 2017): flight-test simulation, step
# responses, robustness analysis, and the `paper` and `robustness` commands.
# Uses every layer below; nothing uses it but the command line.
add_library(optbench_ma2017 STATIC
  flight/closed_loop.cpp
  flight/mission.cpp
  robustness.cpp
  paper_common.cpp)
target_link_libraries(optbench_ma2017 PUBLIC optbench_helicopter optbench_harness TBB::tbb
  PRIVATE $<BUILD_INTERFACE:optbench_warnings>)

# The study's sub-commands (`paper`, `robustness`) are an executable of its
# own, optbench-ma2017, built on the command-line framework every optbench
# executable shares (cli/): the main `optbench` links nothing of the study.
add_executable(optbench-ma2017 paper_command.cpp robustness_command.cpp)
target_link_libraries(optbench-ma2017 PRIVATE optbench_cli_main optbench_ma2017 CLI11::CLI11
  optbench_warnings)
set_target_properties(optbench-ma2017 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
