// What an output may not do: overwrite a file this run reads, or turn a device or pipe
// given as the destination (/dev/null, a FIFO) into a regular file.
#pragma once

#include <string>

namespace omokage {

/// Notes that this run reads `path` (nothing when it does not exist). The readers of
/// photos, points, manifests, timelines and sound call it.
void NoteInputFile(const std::string& path);

/// InputError naming `path` when it is, by any name, a file this run has read: writing
/// there would destroy an input.
void CheckNotAnInput(const std::string& path);

/// The path a finished output is renamed onto: a symbolic link's target (the link
/// stays a link, as /dev/stdout must), else `path` itself.
std::string RenameTarget(const std::string& path);

/// Whether `path` exists and is neither a regular file nor a folder (a device, a FIFO,
/// a socket): writers then write into it instead of renaming a finished file onto it.
bool IsSpecialFile(const std::string& path);

}  // namespace omokage
