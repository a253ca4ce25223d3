// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunStill(const Args&) { throw Failure("'still' is not built yet"); }
}  // namespace omokage
