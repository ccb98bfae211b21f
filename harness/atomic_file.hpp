#pragma once
// Result files: the atomic writer (core/file_io.hpp: temporary file + fsync +
// rename, special files written in place, never renamed over) and the
// bookkeeping of its temporaries ("<target>.<pid>.<n>.partial").
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "../core/file_io.hpp"

namespace optbench {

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

// `label` usable as a file or folder name on any system: every character
// other than a letter, a digit or '-' replaced by '_' (the exporters' folder
// and file names).
std::string file_name_of(std::string label);

// The target a temporary file writes (`file` without ".<pid>.<n>.partial").
std::filesystem::path temporary_target(const std::filesystem::path& file);

}  // namespace optbench
