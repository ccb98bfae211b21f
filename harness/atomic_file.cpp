#include "atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <string>
#include <vector>

namespace optbench {

bool is_temporary_name(const std::string& file_name, long* pid) {
  const std::string_view name(file_name);
  if (!name.ends_with(temporary_suffix)) return false;
  const std::string_view stem = name.substr(0, name.size() - temporary_suffix.size());
  // stem = "<target>.<pid>.<n>": two all-digit fields after a non-empty target.
  const auto counter_dot = stem.rfind('.');
  if (counter_dot == std::string_view::npos || counter_dot == 0) return false;
  const auto pid_dot = stem.rfind('.', counter_dot - 1);
  if (pid_dot == std::string_view::npos || pid_dot == 0) return false;
  const std::string_view pid_text = stem.substr(pid_dot + 1, counter_dot - pid_dot - 1);
  const std::string_view counter_text = stem.substr(counter_dot + 1);
  const auto digits = [](std::string_view t) {
    if (t.empty() || t.size() > 18) return false;
    for (char c : t)
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
  };
  if (!digits(pid_text) || !digits(counter_text)) return false;
  if (pid) *pid = std::stol(std::string(pid_text));
  return true;
}

namespace {

// Removes the temporaries under `dir` (recursively, unreadable folders
// skipped) for which `doomed(path, pid)` holds; how many were removed.
std::size_t remove_temporaries_where(
    const std::filesystem::path& dir,
    const std::function<bool(const std::filesystem::path&, long pid)>& doomed) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return 0;
  std::vector<std::filesystem::path> found;
  for (auto it = std::filesystem::recursive_directory_iterator(
           dir, std::filesystem::directory_options::skip_permission_denied, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    if (!it->is_regular_file(error)) continue;
    long pid = 0;
    if (!is_temporary_name(it->path().filename().string(), &pid)) continue;
    if (doomed(it->path(), pid)) found.push_back(it->path());
  }
  std::size_t removed = 0;
  for (const auto& path : found)
    if (std::filesystem::remove(path, error)) ++removed;
  return removed;
}

}  // namespace

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  return remove_temporaries_where(dir, [](const std::filesystem::path&, long pid) {
    // kill(pid, 0) fails with ESRCH only when no such process exists.
    if (pid == static_cast<long>(::getpid())) return false;
    return pid > 0 && pid <= 0x7fffffffL && ::kill(static_cast<pid_t>(pid), 0) != 0 &&
           errno == ESRCH;
  });
}

std::string file_name_of(std::string label) {
  for (char& c : label)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-')) c = '_';
  return label;
}

std::filesystem::path temporary_target(const std::filesystem::path& file) {
  std::string name = file.filename().string();
  name.resize(name.size() - temporary_suffix.size());  // drop ".partial"
  name.resize(name.rfind('.'));                        // drop ".<n>"
  name.resize(name.rfind('.'));                        // drop ".<pid>"
  return file.parent_path() / name;
}

std::size_t remove_temporaries(const std::filesystem::path& dir,
                               const std::function<bool(const std::filesystem::path&)>& owned) {
  return remove_temporaries_where(
      dir, [&](const std::filesystem::path& path, long) { return owned(temporary_target(path)); });
}

}  // namespace optbench
