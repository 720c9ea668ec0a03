#include "hscot/core/FolderLock.hpp"

#include "hscot/core/Error.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>

namespace hscot {
namespace {

/// The outermost folder of `folder`'s path that does not exist yet (empty when `folder` exists).
std::filesystem::path firstMissing(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::path missing;
  for (std::filesystem::path p = folder; !p.empty() && !std::filesystem::exists(p, error); p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  return missing;
}

/// Whether `fd` is still the file at `path` (another process may have removed a failed run's folder, lock file and
/// all, between our open() and our flock()).
bool stillAt(int fd, const std::filesystem::path& path) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
         opened.st_ino == named.st_ino;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder, std::string_view lockFile, FolderLockMode mode, bool wait,
                       std::string_view purpose, std::vector<std::string> bookkeeping)
    : folder_(folder), lockFile_(lockFile), bookkeeping_(std::move(bookkeeping)),
      exceptionsAtStart_(std::uncaught_exceptions()) {
  const std::filesystem::path path = folder / lockFile;
  for (int attempt = 0;; ++attempt) {
    createdRoot_ = firstMissing(folder);
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) throwInvalid("{}: cannot create folder: {}", folder.string(), error.message());
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throwInvalid("{}: cannot open the lock file: {}", path.string(), std::strerror(errno));
    const int operation = (mode == FolderLockMode::Exclusive ? LOCK_EX : LOCK_SH) | (wait ? 0 : LOCK_NB);
    int status = 0;
    while ((status = ::flock(fd_, operation)) != 0 && errno == EINTR) {
    }
    if (status == 0) {
      if (stillAt(fd_, path) || attempt == 3) return;
      ::close(fd_);  // the folder was removed meanwhile: lock the new one
      continue;
    }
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
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  if (!createdRoot_.empty() && std::uncaught_exceptions() > exceptionsAtStart_) removeUnusedFolder();
  ::close(fd_);  // closing releases the flock
}

void FolderLock::removeUnusedFolder() noexcept {
  // Only with no other holder (the lock taken exclusively, without waiting), and only when the folder holds nothing
  // but the lock file and the owner's bookkeeping: nothing of anyone's results is ever removed.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) return;
  std::error_code error;
  std::vector<std::filesystem::path> entries;
  for (const auto& entry : std::filesystem::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (name != lockFile_ && std::find(bookkeeping_.begin(), bookkeeping_.end(), name) == bookkeeping_.end()) return;
    entries.push_back(entry.path());
  }
  if (error) return;
  for (const std::filesystem::path& entry : entries)
    if (entry.filename() != lockFile_) std::filesystem::remove(entry, error);
  std::filesystem::remove(folder_ / lockFile_, error);
  // The folder, then each parent this lock created, while empty.
  for (std::filesystem::path p = folder_; !p.empty(); p = p.parent_path()) {
    if (!std::filesystem::remove(p, error) || error || p == createdRoot_ || p == p.parent_path()) break;
  }
}

}  // namespace hscot
