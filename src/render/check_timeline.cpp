// PLACEHOLDER: replaced by the real timeline check.
#include "render/check_timeline.h"

#include "util/error.h"

namespace omokage {
void CheckTimelineFile(const std::string&) { throw Failure("timeline checking is not built yet"); }
}  // namespace omokage
