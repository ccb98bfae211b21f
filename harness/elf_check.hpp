#pragma once
// A plugin file checked against its own ELF headers before dlopen: the
// system loader maps the file's PT_LOAD segments and touches them, so a
// copy cut short (a full disk) would end the process with SIGBUS instead of
// an error. Definitions: the System V gABI, "ELF Header" and "Program
// Header" (Tool Interface Standard, Executable and Linking Format 1.2;
// <elf.h>).
#include <filesystem>
#include <string>

namespace optbench {

// ConfigError naming `field`, the file and what is wrong unless `path` is a
// shared object (ET_DYN) for this machine (class, byte order, e_machine of
// this build) whose header, program header table, section header table and
// every PT_LOAD segment's file bytes (p_offset + p_filesz) lie within the file.
void check_elf_shared_object(const std::string& field, const std::filesystem::path& path);

}  // namespace optbench
