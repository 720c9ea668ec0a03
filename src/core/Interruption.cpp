#include "hscot/core/Interruption.hpp"

#include <algorithm>
#include <mutex>

namespace hscot {
namespace {

std::mutex& childMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<pid_t>& children() {
  static std::vector<pid_t> pids;
  return pids;
}

}  // namespace

std::shared_mutex& outputWriteLock() {
  static std::shared_mutex lock;
  return lock;
}

void registerChildProcess(pid_t pid) {
  const std::lock_guard<std::mutex> lock(childMutex());
  children().push_back(pid);
}

void unregisterChildProcess(pid_t pid) {
  const std::lock_guard<std::mutex> lock(childMutex());
  std::erase(children(), pid);
}

std::vector<pid_t> registeredChildProcesses() {
  const std::lock_guard<std::mutex> lock(childMutex());
  return children();
}

}  // namespace hscot
