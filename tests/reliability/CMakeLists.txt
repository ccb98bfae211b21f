# Fault injection, crash safety, numerical robustness and determinism.
optbench_test(reliability_tests LINK optbench_harness optbench_control optbench_helicopter
  SOURCES fault_injection_test.cpp crash_safety_test.cpp numerical_robustness_test.cpp
  parallel_determinism_test.cpp)
# The crash-safety test drives the real executable as a child process.
add_dependencies(reliability_tests optbench)
target_compile_definitions(reliability_tests PRIVATE
  OPTBENCH_EXECUTABLE="$<TARGET_FILE:optbench>")
