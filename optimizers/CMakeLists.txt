# Layer 3: the optimisers. Each may use core/ only.
add_library(optbench_optimizers STATIC
  abc/abc.cpp
  ga/ga.cpp
  de/de.cpp
  pso/pso.cpp
  lshade/lshade.cpp
  jade/jade.cpp
  jde/jde.cpp
  cmaes/cmaes.cpp
  random/random_search.cpp
  registry.cpp)
add_library(optbench::optimizers ALIAS optbench_optimizers)
target_link_libraries(optbench_optimizers PUBLIC optbench_core PRIVATE $<BUILD_INTERFACE:optbench_warnings>)
# Each optimiser's file names its steps configure() and run() in an anonymous
# namespace: one translation unit per file, no unity batches.
set_target_properties(optbench_optimizers PROPERTIES UNITY_BUILD OFF)
