# System identification from flight data (Ma, Wu & Ding 2017, section 2):
# smoothing filter, flight records, generator, sub-model costs, LM refinement.
# Depends on core/ and the helicopter model only.
add_library(optbench_sysid STATIC
  smoothing.cpp
  flight_record.cpp
  discretise.cpp
  submodel.cpp
  generator.cpp
  levenberg_marquardt.cpp
  identification.cpp
  report.cpp
  sysid_problem.cpp)
target_link_libraries(optbench_sysid PUBLIC optbench_core optbench_heli_model optbench_control
  PRIVATE $<BUILD_INTERFACE:optbench_warnings>)
# generator.cpp takes its eigenvalues from the control library
# (control::eigenvalues, Eigen's EigenSolver compiled once there), so it is
# light enough for the unity batch.
