#include "directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "../core/errors.hpp"

namespace optbench {

namespace {

namespace fs = std::filesystem;

int open_lock_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot open lock file '" + path.string() +
                             "': " + std::strerror(errno));
  return fd;
}

// flock without blocking; false when another process holds a conflicting lock.
bool try_flock(int fd, int operation, const fs::path& path) {
  while (::flock(fd, operation | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK) return false;
    throw std::runtime_error("cannot lock '" + path.string() + "': " + std::strerror(errno));
  }
  return true;
}

// The file's text without trailing newlines and spaces.
std::string read_trimmed(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// Records the holder in a file held exclusively (best effort: the lock is
// what protects, the text only names the holder in messages).
void write_holder(int fd, const std::string& what) {
  const std::string text =
      "pid " + std::to_string(::getpid()) + " on host " + host_name() + " (" + what + ")\n";
  if (::ftruncate(fd, 0) == 0) {
    const ssize_t written = ::pwrite(fd, text.data(), text.size(), 0);
    (void)written;
  }
}

void clear_holder(int fd) {
  const int ignored = ::ftruncate(fd, 0);
  (void)ignored;
}

std::string shard_file_name(const Shard& s) {
  return ".lock.shard-" + std::to_string(s.index + 1) + "-of-" + std::to_string(s.count);
}

// Holders of other partitions' shard locks: "(shard 2 of 4: pid ... on host ...)".
std::string running_other_partitions(const fs::path& dir, int count) {
  static const std::regex pattern(R"(\.lock\.shard-(\d+)-of-(\d+))");
  std::string found;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, m, pattern) || std::stoi(m[2].str()) == count) continue;
    const std::string holder = lock_holder(entry.path());
    if (!holder.empty())
      found += (found.empty() ? "" : "; ") + std::string("shard ") + m[1].str() + " of " +
               m[2].str() + ": " + holder;
  }
  return found;
}

}  // namespace

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return {};
  return name;
}

std::string lock_holder(const fs::path& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  const bool free = ::flock(fd, LOCK_SH | LOCK_NB) == 0;
  ::close(fd);  // releases the probe's lock
  if (free) return {};
  const std::string text = read_trimmed(lock_file);
  return text.empty() ? "a process that did not record itself" : text;
}

DirectoryLock::DirectoryLock(const fs::path& dir, std::optional<Shard> shard)
    : dir_(dir), shard_(shard) {
  fs::create_directories(dir);
  const fs::path main_file = dir / ".lock";
  main_fd_ = open_lock_file(main_file);
  try {
    if (!shard_) {
      if (!try_flock(main_fd_, LOCK_EX, main_file)) {
        std::string holder = read_trimmed(main_file);
        if (holder.empty())
          holder = "the shards of a job array (see " + dir.string() + "/.lock.shard-*)";
        throw ConfigError("--out '" + dir.string() + "' is being written by another optbench " +
                          "run: " + holder +
                          "; wait for it to finish or choose another "
                          "output directory");
      }
      write_holder(main_fd_, "whole run");
      return;
    }
    if (!try_flock(main_fd_, LOCK_SH, main_file))
      throw ConfigError(
          "--shard " + std::to_string(shard_->index + 1) + "/" + std::to_string(shard_->count) +
          ": --out '" + dir.string() +
          "' is being written by a whole (unsharded) run: " + read_trimmed(main_file));
    const fs::path shard_file = dir / shard_file_name(*shard_);
    shard_fd_ = open_lock_file(shard_file);
    if (!try_flock(shard_fd_, LOCK_EX, shard_file))
      throw ConfigError("--shard " + std::to_string(shard_->index + 1) + "/" +
                        std::to_string(shard_->count) + " is already running into '" +
                        dir.string() + "': " + read_trimmed(shard_file));
    write_holder(shard_fd_, "shard " + std::to_string(shard_->index + 1) + " of " +
                                std::to_string(shard_->count));
    // Under the suite lock, so two partitions starting together cannot both pass.
    SuiteFileLock guard(dir);
    const std::string others = running_other_partitions(dir, shard_->count);
    if (!others.empty())
      throw ConfigError("--shard " + std::to_string(shard_->index + 1) + "/" +
                        std::to_string(shard_->count) + ": shards of another partition are " +
                        "writing into '" + dir.string() + "' (" + others +
                        "); all tasks of a job array must use the same N");
  } catch (...) {
    if (shard_fd_ >= 0) {
      ::close(shard_fd_);
      shard_fd_ = -1;
    }
    ::close(main_fd_);
    throw;
  }
}

DirectoryLock::~DirectoryLock() {
  if (shard_fd_ >= 0) {
    clear_holder(shard_fd_);
    ::close(shard_fd_);
  }
  if (main_fd_ >= 0) {
    if (!shard_) clear_holder(main_fd_);
    ::close(main_fd_);
  }
}

SuiteFileLock::SuiteFileLock(const fs::path& dir) {
  const fs::path file = dir / ".lock.suite";
  fd_ = open_lock_file(file);
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    ::close(fd_);
    throw std::runtime_error("cannot lock '" + file.string() + "': " + std::strerror(error));
  }
}

SuiteFileLock::~SuiteFileLock() { ::close(fd_); }

}  // namespace optbench
