// Validation of a timeline file without rendering it (omokage check).
#pragma once

#include <string>

namespace omokage {

/// Loads the timeline at `path` and everything it names (its actor, images, speech);
/// throws InputError (file:line:col and the fix) on the first problem.
void CheckTimelineFile(const std::string& path);

}  // namespace omokage
