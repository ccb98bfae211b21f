# Layer 3: problems. Each sub-library may use core/ (and control/ for the
# helicopter and system identification problems).
add_library(optbench_classic STATIC classic/functions.cpp)
target_link_libraries(optbench_classic PUBLIC optbench_core PRIVATE optbench_warnings)

add_library(optbench_heli_model STATIC helicopter/model.cpp)
target_link_libraries(optbench_heli_model PUBLIC optbench_core PRIVATE optbench_warnings)

# Sub-folders add their own libraries here (one line each).
add_subdirectory(sysid)
add_library(optbench_control STATIC control/control.cpp)
target_link_libraries(optbench_control PUBLIC optbench_core PRIVATE optbench_warnings)
add_library(optbench_helicopter STATIC helicopter/design.cpp helicopter/simulation_kernel.cpp
  helicopter/problem.cpp)
target_link_libraries(optbench_helicopter PUBLIC optbench_heli_model optbench_control
  PRIVATE optbench_warnings)

add_library(optbench_problems STATIC registry.cpp)
target_link_libraries(optbench_problems PUBLIC optbench_classic optbench_heli_model
  PRIVATE optbench_warnings)
target_link_libraries(optbench_problems PUBLIC optbench_sysid)
target_link_libraries(optbench_problems PUBLIC optbench_helicopter)
# Flight test, step responses, margins and Monte Carlo (issue 5).
add_subdirectory(helicopter/flight)
