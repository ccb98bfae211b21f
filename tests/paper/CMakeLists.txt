# Links only what it tests (not the whole harness), so it builds and runs
# without the other problem modules.
add_executable(paper_tests flight_test.cpp robustness_test.cpp)
target_link_libraries(paper_tests PRIVATE optbench_heli_flight GTest::gtest GTest::gtest_main
  optbench_warnings)
gtest_discover_tests(paper_tests DISCOVERY_TIMEOUT 120)
