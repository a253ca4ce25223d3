// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunPoints(const Args&) { throw Failure("'points' is not built yet"); }
}  // namespace omokage
