optbench_test(core_tests
  rng_test.cpp
  parameters_test.cpp
  evaluator_test.cpp
  optimizers_test.cpp
  classic_test.cpp)
