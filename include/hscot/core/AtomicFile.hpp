#pragma once
// Output files are written atomically: the content goes to a temporary file beside the target, which is then
// renamed over it. A crash or an error never leaves a partial or corrupt output file behind.

#include <filesystem>
#include <string>
#include <string_view>

namespace hscot {

/// Writes `content` to `path` atomically, creating missing parent folders. Throws std::runtime_error naming the
/// path when the file cannot be written.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// The whole content of a file. Throws std::invalid_argument naming the path when it cannot be read.
[[nodiscard]] std::string readTextFile(const std::filesystem::path& path);

}  // namespace hscot
