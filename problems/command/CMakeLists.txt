# The "command" problem: an external program as the objective (POSIX
# processes and sockets). Depends on core/ only.
add_library(optbench_command STATIC command_problem.cpp process_tree.cpp reply.cpp)
target_link_libraries(optbench_command PUBLIC optbench_core
  PRIVATE $<BUILD_INTERFACE:optbench_warnings>)
