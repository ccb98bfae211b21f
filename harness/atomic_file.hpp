#pragma once
// Writing result files so that a crash, a kill or a full disk never leaves a
// truncated file under the final name: write a temporary file in the same
// directory, flush and fsync it, rename it over the target (atomic on POSIX
// within one file system), then fsync the directory so the rename persists.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace optbench {

// Suffix of temporary files; readers ignore files ending in it.
inline constexpr std::string_view temporary_suffix = ".partial";

// Throws std::runtime_error (with the path and errno text) on failure, after
// removing the temporary file. `before_rename` is a test hook called after
// the data is written and synced, before the rename.
void write_file_atomically(const std::filesystem::path& target, std::string_view content,
                           const std::function<void()>& before_rename = {});

// True for a name this module gives its temporaries: "<target>.<pid>.<n>.partial"
// (pid and n decimal), and the pid it carries.
bool is_temporary_name(const std::string& file_name, long* pid = nullptr);

// Removes, under `dir` (recursively), the temporaries of processes that no
// longer exist (a writer killed between create and rename, e.g. by SIGKILL).
// Files of a live process (another `optbench run` writing into the same
// directory) and files of other names are left alone. Returns how many were
// removed; a file that cannot be removed is left and not counted.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

// Removes, under `dir` (recursively), every temporary whose target (its name
// without ".<pid>.<n>.partial") satisfies `owned`, whatever its pid: for a
// caller that knows no live writer can own those targets (it holds their lock).
std::size_t remove_temporaries(const std::filesystem::path& dir,
                               const std::function<bool(const std::filesystem::path&)>& owned);

// Fails before any work when a file at `path` could not be written: its
// folder is missing or not writable (probed by creating and removing a
// temporary sibling). ConfigError naming `field` and the path.
void check_writable(const std::string& field, const std::filesystem::path& path);

// `label` usable as a file or folder name on any system: every character
// other than a letter, a digit or '-' replaced by '_' (the exporters' folder
// and file names).
std::string file_name_of(std::string label);

// The target a temporary file writes (`file` without ".<pid>.<n>.partial").
std::filesystem::path temporary_target(const std::filesystem::path& file);

}  // namespace optbench
