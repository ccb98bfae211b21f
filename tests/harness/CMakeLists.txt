optbench_test(harness_tests LINK optbench_harness
  SOURCES stats_test.cpp suite_test.cpp runner_test.cpp failed_run_test.cpp
  distributed_test.cpp report_test.cpp export_test.cpp)

# The MPI back-end end to end (starts mpirun and the optbench executable).
if(TARGET optbench_harness_mpi AND MPIEXEC_EXECUTABLE)
  optbench_test(mpi_tests LINK nlohmann_json::nlohmann_json SOURCES mpi_test.cpp)
  add_dependencies(mpi_tests optbench)
  target_compile_definitions(mpi_tests PRIVATE OPTBENCH_BIN="$<TARGET_FILE:optbench>"
    OPTBENCH_MPIRUN="${MPIEXEC_EXECUTABLE}")
endif()

# Outside JSON and number parsing limits (harness/json_io).
optbench_test(json_io_tests LINK optbench_harness SOURCES json_io_test.cpp)

# The plugin loader, with test plugins built as shared modules.
foreach(plugin good_plugin wrong_abi_plugin not_a_plugin)
  add_library(optbench_test_${plugin} MODULE plugins/${plugin}.cpp)
  target_link_libraries(optbench_test_${plugin} PRIVATE optbench_core)
  set_target_properties(optbench_test_${plugin} PROPERTIES CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endforeach()
optbench_test(plugin_tests LINK optbench_harness SOURCES plugin_test.cpp)
add_dependencies(plugin_tests optbench_test_good_plugin optbench_test_wrong_abi_plugin
  optbench_test_not_a_plugin)
target_compile_definitions(plugin_tests PRIVATE
  OPTBENCH_TEST_GOOD_PLUGIN="$<TARGET_FILE:optbench_test_good_plugin>"
  OPTBENCH_TEST_WRONG_ABI_PLUGIN="$<TARGET_FILE:optbench_test_wrong_abi_plugin>"
  OPTBENCH_TEST_NOT_A_PLUGIN="$<TARGET_FILE:optbench_test_not_a_plugin>")

# The convergence recorder's bounded per-iteration trace.
optbench_test(convergence_tests LINK optbench_harness SOURCES convergence_test.cpp)
# A report where every value is a penalty.
optbench_test(report_penalty_tests LINK optbench_harness SOURCES report_penalty_test.cpp)

# The report of control suites: best controllers, step metrics, step responses.
optbench_test(report_controller_tests LINK optbench_harness SOURCES report_controller_test.cpp)

# The run record (RunResult inside RunRecord, controller block), suites as parsed JSON.
optbench_test(run_record_tests LINK optbench_harness SOURCES run_record_test.cpp)
# optimize --out and run --threads through the optbench executable.
optbench_test(record_cli_tests LINK optbench_harness SOURCES record_cli_test.cpp)
add_dependencies(record_cli_tests optbench)
target_compile_definitions(record_cli_tests PRIVATE OPTBENCH_BIN="$<TARGET_FILE:optbench>")
# failed_run_test.cpp and distributed_test.cpp define helpers of the same
# names as runner_test.cpp's (fresh_dir, results_of, quiet) in anonymous
# namespaces: each is compiled on its own, outside the unity batch.
set_source_files_properties(failed_run_test.cpp distributed_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
