#include "process_tree.hpp"

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace optbench::command {

namespace {

struct ProcessInfo {
  pid_t parent = 0, group = 0, session = 0;
  unsigned long long start_time = 0;
};

// Fields 4-6 and 22 of /proc/PID/stat (proc(5)); the command name (field 2) may hold
// spaces and parentheses, so parsing starts after its last ')'.
bool read_stat(pid_t pid, ProcessInfo& info) {
  const std::string path = "/proc/" + std::to_string(pid) + "/stat";
  FILE* f = std::fopen(path.c_str(), "re");
  if (!f) return false;
  char buffer[1024];
  const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, f);
  std::fclose(f);
  buffer[n] = '\0';
  const char* close = std::strrchr(buffer, ')');
  if (!close) return false;
  char state = 0;
  int parent = 0, group = 0, session = 0;
  unsigned long long start_time = 0;
  if (std::sscanf(close + 1,
                  " %c %d %d %d %*d %*d %*u %*u %*u %*u %*u %*u %*u %*d %*d %*d %*d %*d %*d %llu",
                  &state, &parent, &group, &session, &start_time) != 5)
    return false;
  info = {parent, group, session, start_time};
  return true;
}

bool holds_socket(pid_t pid, const std::string& target) {
  const std::string dir = "/proc/" + std::to_string(pid) + "/fd";
  DIR* fds = ::opendir(dir.c_str());
  if (!fds) return false;
  bool found = false;
  char link[64];
  while (const dirent* entry = ::readdir(fds)) {
    if (entry->d_name[0] == '.') continue;
    const std::string path = dir + "/" + entry->d_name;
    const ssize_t n = ::readlink(path.c_str(), link, sizeof link - 1);
    if (n > 0 && static_cast<std::size_t>(n) == target.size() &&
        std::memcmp(link, target.data(), target.size()) == 0) {
      found = true;
      break;
    }
  }
  ::closedir(fds);
  return found;
}

std::map<pid_t, ProcessInfo> scan(pid_t leader, ino_t socket_inode);
}  // namespace

std::vector<ProcessId> program_processes(pid_t leader, ino_t socket_inode) {
  std::vector<ProcessId> out;
  for (const auto& [pid, info] : scan(leader, socket_inode)) out.push_back({pid, info.start_time});
  return out;
}

namespace {
// The processes to end now, by a scan of /proc (empty where it is absent).
std::map<pid_t, ProcessInfo> scan(pid_t leader, ino_t socket_inode) {
  std::map<pid_t, ProcessInfo> all;
  if (DIR* proc = ::opendir("/proc")) {
    while (const dirent* entry = ::readdir(proc)) {
      char* end = nullptr;
      const long pid = std::strtol(entry->d_name, &end, 10);
      if (pid <= 0 || *end != '\0') continue;
      ProcessInfo info;
      if (read_stat(static_cast<pid_t>(pid), info)) all[static_cast<pid_t>(pid)] = info;
    }
    ::closedir(proc);
  }
  const pid_t self = ::getpid();
  const std::string socket_link = "socket:[" + std::to_string(socket_inode) + "]";
  std::map<pid_t, ProcessInfo> found;
  for (const auto& [pid, info] : all) {
    if (pid == self) continue;
    if (info.group == leader || info.session == leader ||
        (socket_inode != 0 && holds_socket(pid, socket_link)))
      found[pid] = info;
  }
  // Descendants of the leader and of everything found (parent chains).
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [pid, info] : all)
      if (pid != self && !found.count(pid) && (info.parent == leader || found.count(info.parent))) {
        found[pid] = info;
        grew = true;
      }
  }
  return found;
}

}  // namespace

void kill_program_processes(pid_t leader, ino_t socket_inode, const std::vector<ProcessId>& known) {
  if (leader <= 0) return;
  // Found before the leader dies, while its children still have it as parent.
  const auto before = scan(leader, socket_inode);
  ::kill(-leader, SIGKILL);
  ::kill(leader, SIGKILL);
  for (const auto& [pid, info] : before) ::kill(pid, SIGKILL);
  for (const ProcessId& p : known) {
    // Only the same process: its start time tells it from a later one that got its pid.
    ProcessInfo info;
    if (read_stat(p.pid, info) && info.start_time == p.start_time) ::kill(p.pid, SIGKILL);
  }
  std::set<pid_t> killed;
  for (int round = 0; round < 8; ++round) {
    bool any_new = false;
    for (const auto& [pid, info] : scan(leader, socket_inode)) {
      if (killed.insert(pid).second) any_new = true;
      ::kill(pid, SIGKILL);
    }
    if (!any_new) return;
  }
}

}  // namespace optbench::command
