#pragma once
// Locks on a results folder, so that two processes never write one folder in ways that disagree.
//   - The run lock (OUT/.hscot-lock), taken without waiting: a whole sweep, which ends by writing the report, holds
//     it exclusively; the shards of one sweep, which may run at once on many nodes, and `hscot report` hold it
//     shared. A second sweep into a folder in use is an error naming the folder.
//   - The manifest lock (OUT/.hscot-manifest-lock), waited for: held exclusively around the manifest's
//     read-merge-write, so that concurrent shards never lose each other's entries.
// Both are flock(2) locks: the kernel releases them when the process ends, however it ends, so a killed run never
// leaves a folder locked. On a file system without locks (ENOLCK, EOPNOTSUPP) the folder is used unlocked.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

enum class FolderLockMode { Shared, Exclusive };

inline constexpr std::string_view kRunLockFile = ".hscot-lock";
inline constexpr std::string_view kManifestLockFile = ".hscot-manifest-lock";

class FolderLock {
 public:
  /// Creates `folder` if needed and locks folder/lockFile. wait = false: throws std::invalid_argument naming the
  /// folder and `purpose` when another process holds the lock in a conflicting mode; wait = true: waits for it.
  /// `bookkeeping`: the files the owner may leave in the folder besides the lock file (a sweep's manifest). When the
  /// lock created the folder and is destroyed while an exception unwinds (the command failed), a folder holding only
  /// those files is removed with them, so that a failed command leaves no empty output folder behind.
  FolderLock(const std::filesystem::path& folder, std::string_view lockFile, FolderLockMode mode, bool wait,
             std::string_view purpose, std::vector<std::string> bookkeeping = {});
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  void removeUnusedFolder() noexcept;

  std::filesystem::path folder_;
  std::string lockFile_;
  std::vector<std::string> bookkeeping_;
  std::filesystem::path createdRoot_;  ///< the outermost folder the constructor created (empty: none)
  int exceptionsAtStart_ = 0;
  int fd_ = -1;
};

}  // namespace hscot
