#pragma once
// Output files are written atomically: the content goes to a temporary file beside the target, which is then
// renamed over it. A crash or an error never leaves a partial or corrupt output file behind.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot {

/// Writes `content` to `path` atomically, creating missing parent folders. Throws std::runtime_error naming the
/// path when the file cannot be written.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Writes several files as one output: every content goes to its temporary file first, and only when all of them are
/// written are they renamed, in the order given (so the last file, e.g. a cell's result file, marks the whole as
/// done). A failure (a full disk) removes every temporary file and replaces none of the files.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// The whole content of an input file: readInputFile (core/InputFile.hpp: a regular file of at most 256 MiB), the
/// one reader of every file a user gives. Throws std::invalid_argument naming the path when it cannot be read.
[[nodiscard]] std::string readTextFile(const std::filesystem::path& path);

}  // namespace hscot
