// Input files (core/InputFile.hpp): only regular files within the size limit are read; every other kind of file, a
// missing file and a symlink loop are refused at once with the path and the true reason.
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/InputFile.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

namespace fs = std::filesystem;

/// The message of the std::invalid_argument that `call` throws ("" when it throws none).
template <typename F>
std::string inputErrorOf(F&& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

struct InputFolder : ::testing::Test {
  fs::path folder = fs::temp_directory_path() / ("hscot-input-file-test-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(folder);
    fs::create_directories(folder);
  }
  void TearDown() override { fs::remove_all(folder); }
};

TEST_F(InputFolder, ReadsARegularFileWhole) {
  writeFileAtomically(folder / "a.json", std::string("{\"a\": 1}\n\0tail", 15));
  EXPECT_EQ(readInputFile(folder / "a.json"), std::string("{\"a\": 1}\n\0tail", 15));
  EXPECT_EQ(requireInputFile(folder / "a.json"), 15U);
  EXPECT_EQ(readTextFile(folder / "a.json").size(), 15U);
  writeFileAtomically(folder / "empty.toml", "");
  EXPECT_EQ(readInputFile(folder / "empty.toml"), "");
  fs::create_symlink(folder / "a.json", folder / "link.json");  // a symbolic link is followed
  EXPECT_EQ(readInputFile(folder / "link.json").size(), 15U);
}

TEST_F(InputFolder, RefusesWhatIsNotARegularFile) {
  const fs::path fifo = folder / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile(fifo); }), fifo.string() + ": not a regular file (a FIFO)");
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile("/dev/zero"); }),
            "/dev/zero: not a regular file (a character device)");
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile("/dev/null"); }),
            "/dev/null: not a regular file (a character device)");
  EXPECT_EQ(inputErrorOf([&] { (void)readTextFile(folder); }), folder.string() + ": not a regular file (a directory)");
}

TEST_F(InputFolder, NamesAMissingFileAndASymlinkLoop) {
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile(folder / "none.json"); }),
            (folder / "none.json").string() + ": no such file");
  fs::create_symlink(folder / "loop-b", folder / "loop-a");
  fs::create_symlink(folder / "loop-a", folder / "loop-b");
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile(folder / "loop-a"); }),
            (folder / "loop-a").string() + ": too many levels of symbolic links");
  EXPECT_TRUE(isPresent(folder / "loop-a"));  // present, so that reading it gives the reason
  EXPECT_FALSE(isPresent(folder / "none.json"));
  writeFileAtomically(folder / "file", "x");
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile(folder / "file" / "inner.json"); }),
            (folder / "file" / "inner.json").string() + ": no such file (a part of the path is not a directory)");
}

TEST_F(InputFolder, RefusesAFileAboveTheLimitBeforeReadingIt) {
  writeFileAtomically(folder / "big.json", std::string(2000, ' '));
  EXPECT_EQ(readInputFile(folder / "big.json", 2000).size(), 2000U);
  EXPECT_EQ(inputErrorOf([&] { (void)readInputFile(folder / "big.json", 1999); }),
            (folder / "big.json").string() + ": 2000 bytes, more than the 1999 bytes an input file may have");
  EXPECT_EQ(kMaxInputFileBytes, 256U * 1024U * 1024U);
}

}  // namespace
}  // namespace hscot
