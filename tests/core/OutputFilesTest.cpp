// Output files (core/AtomicFile.hpp): several files as one output, and what a failure leaves (nothing); the folder
// locks (core/FolderLock.hpp); printable messages (core/PrintableText.hpp).
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/FolderLock.hpp"
#include "hscot/core/PrintableText.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

namespace fs = std::filesystem;

struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    path = fs::temp_directory_path() / ("hscot-output-files-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  [[nodiscard]] std::size_t entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::recursive_directory_iterator(path)) ++n;
    return n;
  }
};

TEST(OutputFilesTest, SeveralFilesAreWrittenTogether) {
  const ScratchFolder scratch;
  writeFilesAtomically(
      {{scratch.path / "cell" / "a.timings.json", "timings\n"}, {scratch.path / "cell" / "a.json", "result\n"}});
  EXPECT_EQ(readTextFile(scratch.path / "cell" / "a.timings.json"), "timings\n");
  EXPECT_EQ(readTextFile(scratch.path / "cell" / "a.json"), "result\n");
  EXPECT_EQ(scratch.entries(), 3u);  // the folder and the two files: no temporary left
}

TEST(OutputFilesTest, AFailedWriteLeavesNeitherFile) {
  const ScratchFolder scratch;
  { std::ofstream(scratch.path / "plain") << "x"; }
  // The second file cannot be created (its folder is a file): the first is not written either.
  EXPECT_THROW(writeFilesAtomically({{scratch.path / "first.json", "1"}, {scratch.path / "plain" / "second.json", "2"}}),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(scratch.path / "first.json"));
  EXPECT_EQ(scratch.entries(), 1u);  // only "plain": no temporary file
}

TEST(OutputFilesTest, RunLocksConflictButSharedOnesDoNot) {
  const ScratchFolder scratch;
  {
    const FolderLock first(scratch.path, kRunLockFile, FolderLockMode::Shared, false, "a shard");
    const FolderLock second(scratch.path, kRunLockFile, FolderLockMode::Shared, false, "another shard");
    EXPECT_THROW(FolderLock(scratch.path, kRunLockFile, FolderLockMode::Exclusive, false, "a sweep"),
                 std::invalid_argument);
  }
  const FolderLock sweep(scratch.path, kRunLockFile, FolderLockMode::Exclusive, false, "a sweep");
  try {
    const FolderLock report(scratch.path, kRunLockFile, FolderLockMode::Shared, false, "hscot report");
    FAIL() << "a shared lock was granted beside an exclusive one";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("in use by another hscot process"), std::string::npos) << error.what();
  }
  // The manifest lock is another file: holding the run lock does not block it.
  const FolderLock manifest(scratch.path, kManifestLockFile, FolderLockMode::Exclusive, true, "the manifest");
}

TEST(OutputFilesTest, ControlCharactersAreEscaped) {
  EXPECT_EQ(printableText(std::string("a\0b\r\n\t\x7f", 7)), "a\\x00b\\r\\n\\t\\x7f");
  EXPECT_EQ(printableText("plain γ ‖w‖"), "plain γ ‖w‖");
}

}  // namespace
}  // namespace hscot
