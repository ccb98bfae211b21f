#include "file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "errors.hpp"

namespace optbench {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw std::runtime_error(what + " '" + path.string() + "': " + std::strerror(error));
}

// What a file of mode `mode` is, in words, for messages.
std::string kind_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  return "not a regular file";
}

// How an output onto `target` is written.
enum class OutputKind { atomic, in_place, refused };

struct OutputPlan {
  OutputKind kind = OutputKind::atomic;
  std::filesystem::path file;  // what is replaced (a link's target) or written in place
  std::string why;             // for `refused`
};

OutputPlan plan_output(const std::filesystem::path& target) {
  struct stat link {};
  if (::lstat(target.c_str(), &link) != 0) return {OutputKind::atomic, target, {}};
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0)
    return {OutputKind::refused, target, "a symbolic link to nothing"};
  if (S_ISREG(st.st_mode)) {
    if (!S_ISLNK(link.st_mode)) return {OutputKind::atomic, target, {}};
    std::error_code error;
    const auto real = std::filesystem::canonical(target, error);
    if (error) return {OutputKind::refused, target, "a symbolic link that cannot be resolved"};
    return {OutputKind::atomic, real, {}};
  }
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return {OutputKind::in_place, target, {}};
  return {OutputKind::refused, target, kind_name(st.st_mode)};
}

[[noreturn]] void refuse(const std::string& field, const std::filesystem::path& path,
                         const std::string& why) {
  throw ConfigError(field + ": '" + path.string() + "' is " + why +
                    ", not a file to write (outputs go to regular files, character devices or "
                    "FIFOs)");
}

// Writes all of `content` to `fd`, retrying short writes and EINTR.
void write_all(int fd, std::string_view content, const std::filesystem::path& path) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", path, errno);
    }
    written += static_cast<std::size_t>(n);
  }
}

// A character device or FIFO: opened without creating or truncating, never
// renamed over. O_NONBLOCK for the open only, so a FIFO without a reader is
// ENXIO instead of a wait; the writes then block as usual.
void write_in_place(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO)
      throw std::runtime_error("cannot write '" + path.string() + "': a FIFO without a reader");
    fail("cannot open", path, errno);
  }
  try {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
      fail("cannot set up", path, errno);
    write_all(fd, content, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail("cannot close", path, errno);
}

// `name` with every control character written as \xNN, for messages.
std::string printable(const std::string& name) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  return target.string() + "." + std::to_string(::getpid()) + "." +
         std::to_string(counter.fetch_add(1)) + std::string(temporary_suffix);
}

void write_file_atomically(const std::filesystem::path& output, std::string_view content,
                           const std::function<void()>& before_rename) {
  const OutputPlan plan = plan_output(output);
  if (plan.kind == OutputKind::refused) refuse("output", output, plan.why);
  if (plan.kind == OutputKind::in_place) return write_in_place(plan.file, content);
  const std::filesystem::path& target = plan.file;
  const std::filesystem::path temp = temporary_name(target);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", temp, errno);
  bool open = true;
  try {
    write_all(fd, content, temp);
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

std::string output_name_problem(const std::string& name) {
  if (name.empty()) return "an empty name";
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "the name '" + printable(name) + "' has a control character";
  return {};
}

void check_writable(const std::string& field, const std::filesystem::path& path) {
  const std::string name = path.string();
  if (const std::string problem = output_name_problem(name); !problem.empty())
    throw ConfigError(field + ": " + problem);
  const OutputPlan plan = plan_output(path);
  if (plan.kind == OutputKind::refused) refuse(field, path, plan.why);
  if (plan.kind == OutputKind::in_place) {
    if (::access(path.c_str(), W_OK) != 0)
      throw ConfigError(field + ": '" + name + "' cannot be written (" + std::strerror(errno) +
                        ")");
    return;
  }
  const std::filesystem::path& target = plan.file;
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw ConfigError(field + ": folder '" + folder.string() + "' of '" + name +
                      "' does not exist");
  const std::filesystem::path probe = temporary_name(target);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    throw ConfigError(field + ": '" + name + "' cannot be written (" + std::strerror(errno) + ")");
  ::close(fd);
  std::filesystem::remove(probe, error);
}

void create_output_folder(const std::string& field, const std::filesystem::path& dir) {
  const std::string name = dir.string();
  if (const std::string problem = output_name_problem(name); !problem.empty())
    throw ConfigError(field + ": " + problem);
  std::error_code error;
  // The deepest part that exists must be a folder (a file in the way is the
  // user's mistake, not a failure of the machine).
  for (std::filesystem::path part = dir; !part.empty(); part = part.parent_path()) {
    if (std::filesystem::exists(part, error)) {
      if (!std::filesystem::is_directory(part, error))
        throw ConfigError(field + " = '" + name + "': '" + part.string() +
                          "' exists and is not a folder");
      break;
    }
    if (part == part.parent_path()) break;
  }
  std::filesystem::create_directories(dir, error);
  if (error)
    throw ConfigError(field + " = '" + name + "': the folder cannot be created (" +
                      error.message() + ")");
}

void remove_written_output(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

void check_readable_kind(const std::string& field, const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  if (S_ISREG(st.st_mode) || S_ISCHR(st.st_mode)) return;
  throw ConfigError(field + ": '" + path.string() + "' is " + kind_name(st.st_mode) +
                    ", not a regular file");
}

}  // namespace optbench
