// core/file_io.hpp: outputs onto special files are written in place (never
// renamed over), refused kinds are ConfigErrors, failed writes name the file
// and leave nothing; non-regular inputs are refused. Device nodes are private
// ones made in a scratch folder (mknod needs root: skipped otherwise), never
// the real /dev.
#include "../../core/file_io.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "tests/support/config_error.hpp"
#include "tests/support/run_files.hpp"
#include "tests/support/text_file.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using testing::config_error_of;
using testing::ScratchDir;

std::string scratch_name(const std::string& test) {
  return "optbench-file-io-" + test + "-" + std::to_string(::getpid());
}

// A private character device like /dev/null (1,3) or /dev/full (1,7); false
// when this process may not make one (not root).
bool make_char_device(const fs::path& path, unsigned minor) {
  return ::mknod(path.c_str(), S_IFCHR | 0666, ::makedev(1, minor)) == 0;
}

bool is_char_device(const fs::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

// A bound Unix socket at `path` (kept open by the returned descriptor).
int make_socket(const fs::path& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  if (fd < 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
    ADD_FAILURE() << "cannot make a socket at " << path << ": " << std::strerror(errno);
  return fd;
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

bool only_entry_is(const fs::path& dir, const fs::path& name) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++n;
    if (entry.path().filename() != name) return false;
  }
  return n == 1;
}

TEST(FileIo, CharacterDeviceIsWrittenInPlaceNotReplaced) {
  const ScratchDir dir(scratch_name("null"));
  fs::create_directories(dir.path());
  const fs::path null = dir / "null";
  if (!make_char_device(null, 3))
    GTEST_SKIP() << "mknod needs root (id -u is " << ::getuid() << ")";
  write_file_atomically(null, "discarded\n");
  EXPECT_TRUE(is_char_device(null)) << "the device was replaced";
  EXPECT_NO_THROW(check_writable("--out", null));
  EXPECT_TRUE(only_entry_is(dir, "null")) << "a temporary was left";
}

TEST(FileIo, FullDeviceIsAnErrorNamingTheFile) {
  const ScratchDir dir(scratch_name("full"));
  fs::create_directories(dir.path());
  const fs::path full = dir / "full";
  if (!make_char_device(full, 7))
    GTEST_SKIP() << "mknod needs root (id -u is " << ::getuid() << ")";
  const std::string error = what_of([&] { write_file_atomically(full, "x"); });
  EXPECT_NE(error.find(full.string()), std::string::npos) << error;
  EXPECT_NE(error.find(std::strerror(ENOSPC)), std::string::npos) << error;
  TextFile text(full);
  text << "a line\n";
  EXPECT_THROW(text.commit(), std::runtime_error);
  EXPECT_TRUE(is_char_device(full));
}

TEST(FileIo, FifoWithAReaderGetsTheContent) {
  const ScratchDir dir(scratch_name("fifo"));
  fs::create_directories(dir.path());
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  // The reader opens first (blocking until the writer comes), so the
  // writer's non-blocking open finds it.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_file_atomically(fifo, "through the pipe\n");
  char buffer[64];
  const ssize_t n = ::read(reader, buffer, sizeof buffer);
  ::close(reader);
  ASSERT_GT(n, 0);
  got.assign(buffer, static_cast<std::size_t>(n));
  EXPECT_EQ(got, "through the pipe\n");
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
}

TEST(FileIo, FifoWithoutAReaderIsAnErrorNotAWait) {
  const ScratchDir dir(scratch_name("fifo-alone"));
  fs::create_directories(dir.path());
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string error = what_of([&] { write_file_atomically(fifo, "x"); });
  EXPECT_NE(error.find("without a reader"), std::string::npos) << error;
  EXPECT_NE(error.find(fifo.string()), std::string::npos) << error;
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
}

TEST(FileIo, OtherKindsAreRefused) {
  const ScratchDir dir(scratch_name("refused"));
  fs::create_directories(dir / "folder");
  const int socket = make_socket(dir / "socket");
  fs::create_symlink(dir / "nothing", dir / "dangling");
  for (const auto& [name, why] : {std::pair<std::string, std::string>{"socket", "is a socket"},
                                  {"folder", "is a folder, not a file"},
                                  {"dangling", "symbolic link to nothing"}}) {
    const fs::path path = dir / name;
    const std::string early = config_error_of([&] { check_writable("--out", path); });
    EXPECT_NE(early.find("--out: '" + path.string() + "' "), std::string::npos) << early;
    EXPECT_NE(early.find(why), std::string::npos) << early;
    EXPECT_NE(config_error_of([&] { write_file_atomically(path, "x"); }).find(why),
              std::string::npos);
  }
  EXPECT_EQ(fs::symlink_status(dir / "socket").type(), fs::file_type::socket);
  EXPECT_EQ(fs::symlink_status(dir / "dangling").type(), fs::file_type::symlink);
  ::close(socket);
}

TEST(FileIo, LinkToARegularFileKeepsTheLink) {
  const ScratchDir dir(scratch_name("link"));
  fs::create_directories(dir / "real");
  write_file_atomically(dir / "real" / "file.json", "old\n");
  fs::create_symlink(fs::path("real") / "file.json", dir / "link.json");
  write_file_atomically(dir / "link.json", "new\n");
  EXPECT_EQ(fs::symlink_status(dir / "link.json").type(), fs::file_type::symlink);
  EXPECT_EQ(testing::read_text(dir / "real" / "file.json"), "new\n");
}

TEST(FileIo, OutputNamesMustBePrintableAndNonEmpty) {
  const ScratchDir dir(scratch_name("names"));
  fs::create_directories(dir.path());
  EXPECT_NE(config_error_of([] { check_writable("--out", ""); }).find("--out: an empty name"),
            std::string::npos);
  const std::string newline = config_error_of([&] { check_writable("--out", dir / "a\nb.json"); });
  EXPECT_NE(newline.find("a\\x0ab.json' has a control character"), std::string::npos) << newline;
  EXPECT_NE(config_error_of([&] { check_writable("--out", dir / "tab\t"); }).find("control"),
            std::string::npos);
  EXPECT_NO_THROW(check_writable("--out", dir / "ok name.json"));
}

TEST(FileIo, TakingBackLeavesSpecialFilesAlone) {
  const ScratchDir dir(scratch_name("take-back"));
  fs::create_directories(dir.path());
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  remove_written_output(fifo);
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  write_file_atomically(dir / "file", "x");
  remove_written_output(dir / "file");
  EXPECT_FALSE(fs::exists(dir / "file"));
}

TEST(FileIo, NonRegularInputsAreRefused) {
  const ScratchDir dir(scratch_name("inputs"));
  fs::create_directories(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const std::string fifo =
      config_error_of([&] { check_readable_kind("suite file", dir / "fifo"); });
  EXPECT_NE(
      fifo.find("suite file: '" + (dir / "fifo").string() + "' is a FIFO, not a regular file"),
      std::string::npos)
      << fifo;
  EXPECT_NE(config_error_of([&] { check_readable_kind("f", dir / "folder"); }).find("is a folder"),
            std::string::npos);
  write_file_atomically(dir / "regular", "x");
  EXPECT_NO_THROW(check_readable_kind("f", dir / "regular"));
  EXPECT_NO_THROW(check_readable_kind("f", "/dev/zero"));  // read within a size limit
  EXPECT_NO_THROW(check_readable_kind("f", dir / "missing"));
}

}  // namespace
}  // namespace optbench
