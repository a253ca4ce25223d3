// Reading input files: a missing file, a folder, a device or a link loop in its place
// gets the same clear error whichever file it is, and no file is read past its type's
// size limit (README.md, "Input limits"), so a huge file or an endless pipe is refused
// instead of filling the memory.
#pragma once

#include <cstddef>
#include <string>

namespace omokage {

/// Size limits of the input files, in bytes.
inline constexpr size_t kMaxTextFileBytes = size_t{16} << 20;    ///< YAML, .pts, meshes, timing
inline constexpr size_t kMaxImageFileBytes = size_t{256} << 20;  ///< PNG and JPEG photos
inline constexpr size_t kMaxSoundFileBytes = size_t{2} << 30;    ///< audio recordings

/// InputError naming `path` unless a regular file or a pipe is there: "no such file; " +
/// `missing_hint` (where relative paths are taken from, say) when nothing is, else what
/// is there instead (a folder, a device, a link loop). Notes `path` as one of the run's
/// inputs (output_guard.h).
void CheckInputFile(const std::string& path, const std::string& missing_hint);

/// The bytes of the file at `path` (CheckInputFile first). InputError when it holds more
/// than `max_bytes`: a regular file is measured before it is read, a pipe while it is.
std::string ReadInputFile(const std::string& path, size_t max_bytes,
                          const std::string& missing_hint);

/// "16 MiB", "1 GiB", "512 bytes": a limit as messages show it.
std::string ByteCount(size_t bytes);

}  // namespace omokage
