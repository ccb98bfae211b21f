# The study's own tests: flight-test simulation and robustness analysis.
add_executable(ma2017_tests flight_test.cpp robustness_test.cpp heading_divergence_test.cpp)
target_link_libraries(ma2017_tests PRIVATE optbench_ma2017 GTest::gtest GTest::gtest_main
  optbench_warnings)
target_compile_options(ma2017_tests PRIVATE ${OPTBENCH_TEST_COMPILE_OPTIONS})
gtest_discover_tests(ma2017_tests DISCOVERY_TIMEOUT 120)
