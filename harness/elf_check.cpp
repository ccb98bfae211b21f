#include "elf_check.hpp"

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "../core/errors.hpp"

namespace optbench {

namespace {

#if defined(__x86_64__)
constexpr std::uint16_t native_machine = EM_X86_64;
#elif defined(__aarch64__)
constexpr std::uint16_t native_machine = EM_AARCH64;
#else
#error "plugin ELF check: add this machine's e_machine"
#endif

// Reads exactly `size` bytes at `offset`; false when the file is shorter.
bool read_at(int fd, void* out, std::size_t size, std::uint64_t offset) {
  auto* bytes = static_cast<char*>(out);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::pread(fd, bytes + got, size - got, static_cast<off_t>(offset + got));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    got += static_cast<std::size_t>(n);
  }
  return true;
}

// True when the table [offset, offset + count * entry) lies within `file_size`.
bool within(std::uint64_t offset, std::uint64_t count, std::uint64_t entry,
            std::uint64_t file_size) {
  if (entry != 0 && count > file_size / entry) return false;
  const std::uint64_t bytes = count * entry;
  return offset <= file_size && bytes <= file_size - offset;
}

}  // namespace

void check_elf_shared_object(const std::string& field, const std::filesystem::path& path) {
  const std::string name = field + ": plugin '" + path.string() + "'";
  const auto bad = [&](const std::string& why) -> ConfigError {
    return ConfigError(name + " is not a loadable shared object: " + why);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ConfigError(name + " cannot be opened: " + std::strerror(errno));
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) throw ConfigError(name + " is not a file");
  const auto file_size = static_cast<std::uint64_t>(st.st_size);
  Elf64_Ehdr header{};
  unsigned char magic[SELFMAG] = {};
  if (!read_at(fd, magic, SELFMAG, 0) || std::memcmp(magic, ELFMAG, SELFMAG) != 0)
    throw bad("no ELF magic number");
  if (!read_at(fd, &header, sizeof header, 0))
    throw bad("shorter (" + std::to_string(file_size) + " bytes) than an ELF header: truncated?");
  if (header.e_ident[EI_CLASS] != ELFCLASS64) throw bad("not a 64-bit ELF file");
  const unsigned char native_data =
      __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;
  if (header.e_ident[EI_DATA] != native_data) throw bad("another byte order");
  if (header.e_ident[EI_VERSION] != EV_CURRENT) throw bad("unknown ELF version");
  if (header.e_type != ET_DYN)
    throw bad("not a shared object (e_type " + std::to_string(header.e_type) + ")");
  if (header.e_machine != native_machine)
    throw bad("built for another machine (e_machine " + std::to_string(header.e_machine) + ")");
  if (header.e_phentsize != sizeof(Elf64_Phdr) || header.e_phnum == 0)
    throw bad("no valid program header table");
  if (!within(header.e_phoff, header.e_phnum, header.e_phentsize, file_size))
    throw bad("its program header table ends past the end of the file (" +
              std::to_string(file_size) + " bytes): truncated?");
  if (header.e_shoff != 0 && !within(header.e_shoff, header.e_shnum, header.e_shentsize, file_size))
    throw bad("its section header table ends past the end of the file (" +
              std::to_string(file_size) + " bytes): truncated?");
  std::vector<Elf64_Phdr> segments(header.e_phnum);
  if (!read_at(fd, segments.data(), segments.size() * sizeof(Elf64_Phdr), header.e_phoff))
    throw bad("its program header table cannot be read");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Elf64_Phdr& s = segments[i];
    if (s.p_type != PT_LOAD) continue;
    if (!within(s.p_offset, 1, s.p_filesz, file_size))
      throw bad("loadable segment " + std::to_string(i) + " (bytes " + std::to_string(s.p_offset) +
                " to " + std::to_string(s.p_offset + s.p_filesz) +
                ") ends past the end of the file (" + std::to_string(file_size) +
                " bytes): truncated?");
  }
}

}  // namespace optbench
