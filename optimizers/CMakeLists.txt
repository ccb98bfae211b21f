# Layer 2: the optimisers. Each may use core/ only.
add_library(optbench_optimizers STATIC
  abc/abc.cpp
  ga/ga.cpp
  de/de.cpp
  pso/pso.cpp
  registry.cpp)
target_link_libraries(optbench_optimizers PUBLIC optbench_core PRIVATE optbench_warnings)
