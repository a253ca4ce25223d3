// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunRender(const Args&) { throw Failure("'render' is not built yet"); }
}  // namespace omokage
