#include "hscot/core/FolderLock.hpp"

#include "hscot/core/Error.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hscot {

FolderLock::FolderLock(const std::filesystem::path& folder, std::string_view lockFile, FolderLockMode mode, bool wait,
                       std::string_view purpose) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throwInvalid("{}: cannot create folder: {}", folder.string(), error.message());
  const std::filesystem::path path = folder / lockFile;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throwInvalid("{}: cannot open the lock file: {}", path.string(), std::strerror(errno));
  const int operation = (mode == FolderLockMode::Exclusive ? LOCK_EX : LOCK_SH) | (wait ? 0 : LOCK_NB);
  int status = 0;
  while ((status = ::flock(fd_, operation)) != 0 && errno == EINTR) {
  }
  if (status == 0) return;
  const int reason = errno;
  ::close(fd_);
  fd_ = -1;
  if (reason == ENOLCK || reason == EOPNOTSUPP) return;  // no locks on this file system: unlocked, as documented
  if (reason == EWOULDBLOCK)
    throwInvalid("{}: in use by another hscot process (a sweep or a report is writing it); wait for it to end or "
                 "choose another folder ({})",
                 folder.string(), purpose);
  throwInvalid("{}: cannot lock: {} ({})", path.string(), std::strerror(reason), purpose);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace hscot
