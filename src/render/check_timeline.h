// Validation of a timeline file without rendering it (omokage check).
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// Loads the timeline at `path` and everything it names (its actor, images, speech);
/// throws InputError (file:line:col and the fix) on the first problem. Returns what
/// is allowed but likely unmeant, as warnings (frames that show no face).
std::vector<std::string> CheckTimelineFile(const std::string& path);

}  // namespace omokage
