optbench_test(sysid_tests
  smoothing_test.cpp
  flight_record_test.cpp
  identification_test.cpp)
