# The README's code samples, compiled, run or checked against the program
# (readme_samples.py says how each kind is checked).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME docs_readme_samples
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_samples.py
      $<TARGET_FILE:optbench> ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()
