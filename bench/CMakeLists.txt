# Google Benchmark programs. Each bench_*.cpp is its own executable.
function(optbench_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE optbench_harness benchmark::benchmark optbench_warnings)
endfunction()

optbench_bench(bench_optimizers bench_optimizers.cpp)
find_package(pagmo QUIET)
if(pagmo_FOUND)
  target_link_libraries(bench_optimizers PRIVATE Pagmo::pagmo)
  target_compile_definitions(bench_optimizers PRIVATE OPTBENCH_HAVE_PAGMO)
  message(STATUS "pagmo2 found: bench_optimizers compares against it")
endif()
optbench_bench(bench_helicopter bench_helicopter.cpp)
