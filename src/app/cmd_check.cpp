// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunCheck(const Args&) { throw Failure("'check' is not built yet"); }
}  // namespace omokage
