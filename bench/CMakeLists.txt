# Google Benchmark programs. Each bench_*.cpp is its own executable.
function(optbench_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE optbench_harness benchmark::benchmark optbench_warnings)
endfunction()
