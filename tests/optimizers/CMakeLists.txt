optbench_test(optimizer_tests LINK optbench_optimizers optbench_problems
  SOURCES optimizers_test.cpp contract_test.cpp cmaes_test.cpp de_family_test.cpp defaults_test.cpp
  jde_test.cpp)
