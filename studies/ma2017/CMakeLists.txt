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

# The study's sub-commands, compiled as sources of `optbench` (an interface
# library's sources become the linking target's), so that their
# self-registration is kept and they share the executable's unity batch: the
# CLI11 templates every command instantiates are compiled once
# (results/build.md).
add_library(optbench_ma2017_commands INTERFACE)
target_sources(optbench_ma2017_commands INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/robustness_command.cpp)
target_link_libraries(optbench_ma2017_commands INTERFACE optbench_ma2017 CLI11::CLI11)
