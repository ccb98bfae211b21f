# The study's own tests: flight-test simulation and robustness analysis.
add_executable(ma2017_tests flight_test.cpp robustness_test.cpp heading_divergence_test.cpp)
target_link_libraries(ma2017_tests PRIVATE optbench_ma2017 GTest::gtest GTest::gtest_main
  optbench_warnings)
target_compile_options(ma2017_tests PRIVATE ${OPTBENCH_TEST_COMPILE_OPTIONS})
gtest_discover_tests(ma2017_tests DISCOVERY_TIMEOUT 120)
# Defines its own baseline_z in an anonymous namespace, as flight_test.cpp
# does: compiled on its own, outside the unity batch.
set_source_files_properties(heading_divergence_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
