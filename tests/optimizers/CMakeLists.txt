optbench_test(optimizer_tests LINK optbench_optimizers optbench_problems
  SOURCES optimizers_test.cpp contract_test.cpp cmaes_test.cpp de_family_test.cpp defaults_test.cpp
  jde_test.cpp)
# defaults_test.cpp and cmaes_test.cpp each define a kBudget in an anonymous
# namespace: the former is compiled on its own, outside the unity batch.
set_source_files_properties(defaults_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
