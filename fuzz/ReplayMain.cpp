// The main of the fuzz targets where libFuzzer is not linked (gcc builds; fuzz/CMakeLists.txt): runs
// LLVMFuzzerTestOneInput once on each input named on the command line, a file or every file of a folder (in name
// order), as libFuzzer does with file arguments. A finding (a crash, an abort, an exception that escapes the target)
// ends the process with the input's name as the last line printed. Arguments starting with '-' (libFuzzer's flags)
// are ignored.
#include "hscot/core/AtomicFile.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument.starts_with("-")) continue;
    const std::filesystem::path path(argument);
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (std::filesystem::is_regular_file(path, error)) {
      inputs.push_back(path);
    } else {
      std::fprintf(stderr, "replay: %s: no such file or folder\n", argument.c_str());
      return 1;
    }
  }
  for (const std::filesystem::path& path : inputs) {
    std::string bytes;
    try {
      bytes = hscot::readTextFile(path);
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "replay: %s\n", error.what());
      return 1;
    }
    std::printf("Running: %s\n", path.c_str());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("Executed %zu inputs\n", inputs.size());
  return 0;
}
