#include "hscot/core/InputFile.hpp"

#include "hscot/core/Error.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <string_view>

namespace hscot {
namespace {

/// What a file that is not a regular file is, for the message.
std::string_view kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a file of an unknown kind";
}

/// Throws the error of a failed stat() or open() of `path`.
[[noreturn]] void throwSystemError(const std::filesystem::path& path, int error) {
  if (error == ENOENT) throwInvalid("{}: no such file", path.string());
  if (error == ELOOP) throwInvalid("{}: too many levels of symbolic links", path.string());
  if (error == ENOTDIR) throwInvalid("{}: no such file (a part of the path is not a directory)", path.string());
  std::string reason = std::strerror(error);
  if (!reason.empty()) reason[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(reason[0])));
  throwInvalid("{}: cannot read: {}", path.string(), reason);
}

/// "268435456 bytes (256 MiB)", "1999 bytes": the limit in a message.
std::string limitText(std::uintmax_t maxBytes) {
  if (maxBytes >= (1U << 20) && maxBytes % (1U << 20) == 0)
    return fmt::format("{} bytes ({} MiB)", maxBytes, maxBytes >> 20);
  return fmt::format("{} bytes", maxBytes);
}

/// Throws unless `info` is a regular file of at most `maxBytes`.
void requireRegular(const std::filesystem::path& path, const struct stat& info, std::uintmax_t maxBytes) {
  if (!S_ISREG(info.st_mode)) throwInvalid("{}: not a regular file ({})", path.string(), kindOf(info.st_mode));
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > maxBytes)
    throwInvalid("{}: {} bytes, more than the {} an input file may have", path.string(), size, limitText(maxBytes));
}

}  // namespace

std::uintmax_t requireInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throwSystemError(path, errno);
  requireRegular(path, info, maxBytes);
  return static_cast<std::uintmax_t>(info.st_size);
}

bool isPresent(const std::filesystem::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0;
}

std::string readInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  const std::uintmax_t size = requireInputFile(path, maxBytes);
  // O_NONBLOCK: should the file have become a FIFO since the stat(), the open does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throwSystemError(path, errno);
  const struct Closer {
    int descriptor;
    ~Closer() { ::close(descriptor); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) throwSystemError(path, errno);
  requireRegular(path, info, maxBytes);
  std::string content;
  content.reserve(static_cast<std::size_t>(size));
  char buffer[65536];
  while (true) {  // to the end of the file, which may have grown since: never beyond maxBytes
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      throwSystemError(path, errno);
    }
    content.append(buffer, static_cast<std::size_t>(got));
    if (content.size() > maxBytes)
      throwInvalid("{}: more than the {} an input file may have", path.string(), limitText(maxBytes));
  }
  return content;
}

}  // namespace hscot
