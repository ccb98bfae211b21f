# Flight-test simulation, step responses and robustness analysis of the
# helicopter hover controller (issue 5). Uses the model and the control toolkit.
add_library(optbench_heli_flight STATIC
  design.cpp
  closed_loop.cpp
  mission.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../robustness.cpp)
target_link_libraries(optbench_heli_flight PUBLIC optbench_helicopter optbench_heli_model optbench_control TBB::tbb
  PRIVATE optbench_warnings)
