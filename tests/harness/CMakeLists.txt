optbench_test(harness_tests
  stats_test.cpp
  suite_test.cpp
  runner_test.cpp
  failed_run_test.cpp)
