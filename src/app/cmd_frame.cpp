// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunFrame(const Args&) { throw Failure("'frame' is not built yet"); }
}  // namespace omokage
