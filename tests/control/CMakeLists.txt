optbench_test(control_tests LINK optbench_control SOURCES control_test.cpp kernels_test.cpp margins_test.cpp step_info_test.cpp
  controller_writers_test.cpp dispatch_test.cpp)
# The kernels of control/kernels.hpp at many sizes: a translation unit of its own.
# Compiled as the libraries are (-O3), not at the tests' level.
set_source_files_properties(kernels_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_OPTIONS $<$<CONFIG:Release>:-O3>)
