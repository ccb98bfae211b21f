#pragma once
// Files in and out, the same rules for every layer (the rules are listed in
// the top README.md, "Robustness"):
// - Output onto a regular file (or a name that does not exist yet) is atomic:
//   a temporary in the same folder, every write and the close checked, fsync,
//   rename over the target, fsync of the folder. A crash, a kill or a full
//   disk never leaves a truncated file under the final name. A symbolic link
//   to a regular file keeps the link: the file it names is replaced.
// - Output onto a character device or a FIFO (/dev/null, /dev/stdout on a
//   pipe, a named pipe) is written in place, every write and the close
//   checked: such a node is never renamed over. A FIFO without a reader is
//   an error, not a wait.
// - Output onto anything else that exists (a folder, a block device, a
//   socket, a dangling symbolic link) is refused (ConfigError).
// - Input files must be regular files or character devices (read within a
//   size limit, so /dev/zero is an error); a FIFO (which would block with no
//   writer), a socket, a block device or a folder is refused (ConfigError).
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

namespace optbench {

// Suffix of temporary files; readers ignore files ending in it.
inline constexpr std::string_view temporary_suffix = ".partial";

// A name "<target>.<pid>.<n>.partial" unique to this process and call.
std::filesystem::path temporary_name(const std::filesystem::path& target);

// Writes `content` to `target` by the rules above. Throws std::runtime_error
// naming the file and the errno text on a failed write (after removing the
// temporary), ConfigError for a target of a refused kind. `before_rename` is
// a test hook called after the data is written and synced, before the
// rename (not called for in-place writes).
void write_file_atomically(const std::filesystem::path& target, std::string_view content,
                           const std::function<void()>& before_rename = {});

// A text output built in memory and written by `commit()` with
// write_file_atomically, so a failed write (a full disk) leaves no truncated
// file and is an error naming the file. Destroyed without `commit()`, it
// writes nothing.
class TextFile : public std::ostringstream {
 public:
  explicit TextFile(std::filesystem::path path) : path_(std::move(path)) {}
  // Spelled out: the implicit one would copy the virtual base std::basic_ios.
  TextFile(TextFile&& other) noexcept
      : std::ostringstream(std::move(other)), path_(std::move(other.path_)) {}
  const std::filesystem::path& path() const { return path_; }
  void commit() { write_file_atomically(path_, view()); }

 private:
  std::filesystem::path path_;
};

// Removes a file this process has just written with write_file_atomically
// (taking the output back, e.g. on Ctrl-C during the write): a regular file
// is removed, a character device or FIFO written in place is left alone.
void remove_written_output(const std::filesystem::path& path);

// What is wrong with `name` as the name of an output (a file or folder to
// write): "" when nothing; otherwise "an empty name" or that it has a
// control character (a newline, a tab), quoted with those as \xNN.
std::string output_name_problem(const std::string& name);

// Fails before any work when a file at `path` could not be written: an empty
// name, a control character in it, a missing or unwritable folder (probed by
// creating and removing a temporary sibling), a target of a refused kind.
// ConfigError naming `field` and the path.
void check_writable(const std::string& field, const std::filesystem::path& path);

// Creates the folder `dir` (and its parents) for outputs; ConfigError naming
// `field` and the path when a part of it exists and is not a folder, or it
// cannot be created (a read-only or unwritable parent).
void create_output_folder(const std::string& field, const std::filesystem::path& dir);

// ConfigError naming `field` when `path` exists and is not a regular file or
// a character device (follows symbolic links). Missing files pass: opening
// them reports that.
void check_readable_kind(const std::string& field, const std::filesystem::path& path);

}  // namespace optbench
