# GoogleTest suites, one executable per module (each sub-folder owns its own).
include(GoogleTest)

# optbench_test(NAME SOURCES...): a test executable linked against everything.
function(optbench_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE optbench_harness GTest::gtest GTest::gtest_main
    optbench_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "OPTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(helicopter)
add_subdirectory(sysid)
add_subdirectory(harness)
add_subdirectory(reliability)
add_subdirectory(fuzz)
add_subdirectory(paper)
