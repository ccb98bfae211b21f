# Fault injection, crash safety and numerical robustness (issue 7).
optbench_test(reliability_tests
  fault_injection_test.cpp
  crash_safety_test.cpp
  numerical_robustness_test.cpp
  parallel_determinism_test.cpp)
target_link_libraries(reliability_tests PRIVATE optbench_control)
# The helicopter design chain (issue 3) once its library exists.
if(TARGET optbench_helicopter)
  target_sources(reliability_tests PRIVATE helicopter_robustness_test.cpp)
  target_link_libraries(reliability_tests PRIVATE optbench_helicopter)
endif()
# The crash-safety test drives the real executable as a child process.
add_dependencies(reliability_tests optbench)
target_compile_definitions(reliability_tests PRIVATE
  OPTBENCH_EXECUTABLE="$<TARGET_FILE:optbench>")
