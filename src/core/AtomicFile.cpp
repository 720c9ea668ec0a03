#include "hscot/core/AtomicFile.hpp"

#include "hscot/core/InputFile.hpp"
#include "hscot/core/Interruption.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <shared_mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace hscot {
namespace {

/// ".tmp-<host>-<pid>-<n>": unique per write even when many processes on many nodes of a shared file system (the
/// shards of a sweep) or many threads of one process write into the same folder at once.
std::string temporarySuffix() {
  static std::atomic<unsigned long> writes{0};
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return fmt::format(".tmp-{}-{}-{}", host[0] != '\0' ? host : "host", ::getpid(), writes.fetch_add(1));
}

/// Creates `path` and writes `content` to it; "" on success, else what failed (a full disk shows at write or close).
std::string writeWholeFile(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fmt::format("cannot open for writing: {}", std::strerror(errno));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "no progress";
      ::close(fd);
      return fmt::format("write failed: {}", reason);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) return fmt::format("write failed: {}", std::strerror(errno));
  return {};
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeFilesAtomically({{path, std::string(content)}});
}

void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  namespace fs = std::filesystem;
  // Held from the first temporary file to the last rename: an interrupted process waits for it (core/Interruption.hpp).
  const std::shared_lock<std::shared_mutex> writing(outputWriteLock());
  std::vector<fs::path> temporaries;
  const auto removeTemporaries = [&] {
    std::error_code ignored;
    for (const fs::path& temporary : temporaries) fs::remove(temporary, ignored);
  };
  for (const auto& [path, content] : files) {
    std::error_code error;
    const fs::path parent = path.parent_path();
    if (!parent.empty()) {
      fs::create_directories(parent, error);
      if (error) {
        removeTemporaries();
        throw std::runtime_error(fmt::format("{}: cannot create folder: {}", parent.string(), error.message()));
      }
    }
    temporaries.push_back(path.string() + temporarySuffix());
    if (const std::string problem = writeWholeFile(temporaries.back(), content); !problem.empty()) {
      removeTemporaries();
      throw std::runtime_error(fmt::format("{}: {}", path.string(), problem));
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code error;
    fs::rename(temporaries[i], files[i].first, error);
    if (error) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(i));
      removeTemporaries();
      throw std::runtime_error(fmt::format("{}: cannot replace: {}", files[i].first.string(), error.message()));
    }
  }
}

std::string readTextFile(const std::filesystem::path& path) { return readInputFile(path); }

}  // namespace hscot
