#pragma once
// The files a user gives hscot to read (configs, MDP and family files, layout texts, answers and query files) are read
// through one function, readInputFile, under one rule: only a regular file of at most kMaxInputFileBytes is read.
//   - A FIFO, a device (/dev/zero, /dev/null), a socket or a directory is refused before it is opened, from its
//     stat(): "PATH: not a regular file (a FIFO)". Nothing blocks (a FIFO without a writer) and nothing is read
//     without end (/dev/zero).
//   - A larger file is refused before anything is allocated for it: "PATH: 300000000 bytes, more than the
//     268435456 bytes (256 MiB) an input file may have".
//   - A missing file is "PATH: no such file"; a symlink loop "PATH: too many levels of symbolic links"; any other
//     failure names PATH and the system's reason ("permission denied").
// Every error is a std::invalid_argument whose message starts with PATH.

#include <cstdint>
#include <filesystem>
#include <string>

namespace hscot {

/// The largest input file read (256 MiB): far above any config, MDP, family or answers file (a 10,000-state MDP file is
/// a few MB), small enough that reading one never exhausts memory.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;

/// The size of `path` when it names a regular file of at most `maxBytes` (symbolic links followed); otherwise throws
/// std::invalid_argument as above. Only stat()s the file: it never opens it.
std::uintmax_t requireInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes = kMaxInputFileBytes);

/// The whole content of the file at `path`, checked by requireInputFile first (the opened file is checked again, so
/// a file replaced in between by a FIFO or grown beyond `maxBytes` is refused too).
[[nodiscard]] std::string readInputFile(const std::filesystem::path& path,
                                        std::uintmax_t maxBytes = kMaxInputFileBytes);

/// Whether anything is at `path` (a symbolic link counts, even a broken or looping one, so reading it then gives the
/// true reason). Never throws, unlike std::filesystem::exists on a symlink loop: for the optional files of a folder.
[[nodiscard]] bool isPresent(const std::filesystem::path& path);

}  // namespace hscot
