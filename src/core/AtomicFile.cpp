#include "hscot/core/AtomicFile.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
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

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path parent = path.parent_path();
  if (!parent.empty()) {
    fs::create_directories(parent, error);
    if (error) throw std::runtime_error(fmt::format("{}: cannot create folder: {}", parent.string(), error.message()));
  }
  const fs::path temporary = path.string() + temporarySuffix();
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", temporary.string()));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, error);
      throw std::runtime_error(fmt::format("{}: write failed", path.string()));
    }
  }
  fs::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(fmt::format("{}: cannot replace: {}", path.string(), error.message()));
  }
}

std::string readTextFile(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw std::invalid_argument(fmt::format("{}: no such file", path.string()));
  if (std::filesystem::is_directory(path, error))
    throw std::invalid_argument(fmt::format("{}: is a folder, expected a file", path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot open for reading", path.string()));
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

}  // namespace hscot
