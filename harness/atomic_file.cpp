#include "optbench/harness/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "optbench/core/errors.hpp"

namespace optbench {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw std::runtime_error(what + " '" + path.string() + "': " + std::strerror(error));
}

// Unique per process and call, so concurrent writers never share a temp file.
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  return target.string() + "." + std::to_string(::getpid()) + "." +
         std::to_string(counter.fetch_add(1)) + std::string(temporary_suffix);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target, std::string_view content,
                           const std::function<void()>& before_rename) {
  const std::filesystem::path temp = temporary_name(target);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", temp, errno);
  bool open = true;
  try {
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail("cannot write", temp, errno);
      }
      written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) fail("cannot sync", temp, errno);
    open = false;
    if (::close(fd) != 0) fail("cannot close", temp, errno);
  } catch (...) {
    if (open) ::close(fd);
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  try {
    if (before_rename) before_rename();
    if (::rename(temp.c_str(), target.c_str()) != 0) fail("cannot rename onto", target, errno);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);  // best effort: some file systems refuse fsync on directories
    ::close(dir_fd);
  }
}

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
  name.resize(name.size() - temporary_suffix.size());     // drop ".partial"
  name.resize(name.rfind('.'));                            // drop ".<n>"
  name.resize(name.rfind('.'));                            // drop ".<pid>"
  return file.parent_path() / name;
}

std::size_t remove_temporaries(const std::filesystem::path& dir,
                               const std::function<bool(const std::filesystem::path&)>& owned) {
  return remove_temporaries_where(
      dir, [&](const std::filesystem::path& path, long) { return owned(temporary_target(path)); });
}

void check_writable(const std::string& field, const std::filesystem::path& path) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw ConfigError(field + ": folder '" + folder.string() + "' of '" + path.string() +
                      "' does not exist");
  if (std::filesystem::is_directory(path, error))
    throw ConfigError(field + ": '" + path.string() + "' is a folder, not a file");
  const std::filesystem::path probe = temporary_name(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    throw ConfigError(field + ": '" + path.string() + "' cannot be written (" +
                      std::strerror(errno) + ")");
  ::close(fd);
  std::filesystem::remove(probe, error);
}

}  // namespace optbench
