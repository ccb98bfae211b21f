# Fuzzing of every parser of outside input. The entries and the
# corpus replay test are part of the ordinary build; the libFuzzer executables
# only of a clang build with OPTBENCH_FUZZ=ON (see scripts/fuzz.sh).
add_library(optbench_fuzz_entries STATIC fuzz_entries.cpp)
target_link_libraries(optbench_fuzz_entries PUBLIC optbench_harness PRIVATE optbench_warnings)
target_include_directories(optbench_fuzz_entries PUBLIC ${PROJECT_SOURCE_DIR})

optbench_test(fuzz_corpus_tests LINK optbench_fuzz_entries SOURCES corpus_replay_test.cpp)
target_link_libraries(fuzz_corpus_tests PRIVATE optbench_fuzz_entries)
target_compile_definitions(fuzz_corpus_tests PRIVATE
  OPTBENCH_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")

option(OPTBENCH_FUZZ "Build libFuzzer targets (needs clang; see scripts/fuzz.sh)" OFF)
if(OPTBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OPTBENCH_FUZZ needs clang++ (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  foreach(entry suite_file model_file flight_record cli_values parameters cli_lists command_reply)
    add_executable(fuzz_${entry} fuzz_target.cpp)
    target_compile_definitions(fuzz_${entry} PRIVATE OPTBENCH_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${entry} PRIVATE optbench_fuzz_entries)
    target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
# Without the precompiled header (and so outside a unity batch, whose file
# would include it): compiled with it, GCC 12 inlines libstdc++'s std::string
# operator+ of a literal and a temporary differently and reports the
# -Wstringop-overflow false positive described in control/CMakeLists.txt.
set_source_files_properties(fuzz_entries.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  SKIP_UNITY_BUILD_INCLUSION ON)
