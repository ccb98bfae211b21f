#pragma once
// Ending an external program together with everything it started. A kill of
// its process group misses children that left the group (setsid, a shell
// with job control) and so keep its stdin/stdout open or live on after
// optbench; these are found in /proc (Linux) by their session, their parent
// chain and the socket they hold.
#include <sys/types.h>

#include <vector>

namespace optbench::command {

// A process, told from a later one with the same pid by its start time.
struct ProcessId {
  pid_t pid = 0;
  unsigned long long start_time = 0;  // field 22 of /proc/PID/stat
};

// Every process of the session or group `leader`, every descendant of
// `leader` and every process holding the socket of inode `socket_inode` (0:
// none), now; empty where /proc is not readable. Taken while the program
// lives, it still finds children that left its session and hold nothing of
// ours (after its exit they have another parent).
std::vector<ProcessId> program_processes(pid_t leader, ino_t socket_inode);

// SIGKILL to the process group `leader`, to the `known` processes that still
// run, and, by /proc, to everything program_processes finds, in rounds until
// a round finds no one new (children forked meanwhile). Reaps nothing: the
// caller waits for `leader` (its child), which is still a zombie, so its pid
// is not reused meanwhile.
void kill_program_processes(pid_t leader, ino_t socket_inode,
                            const std::vector<ProcessId>& known = {});

}  // namespace optbench::command
