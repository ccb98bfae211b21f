optbench_test(sysid_tests LINK optbench_sysid optbench_optimizers optbench_problems
  SOURCES smoothing_test.cpp flight_record_test.cpp identification_test.cpp report_test.cpp)
