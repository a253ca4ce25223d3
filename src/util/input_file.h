// The first check of every reader of an input file, so that a missing file or a folder
// in its place gets the same clear error whichever file it is.
#pragma once

#include <string>

namespace omokage {

/// InputError naming `path` unless something other than a folder is there: "no such
/// file; " + `missing_hint` (where relative paths are taken from, say) when nothing is,
/// or that it is a folder. Notes `path` as one of the run's inputs (output_guard.h).
void CheckInputFile(const std::string& path, const std::string& missing_hint);

}  // namespace omokage
