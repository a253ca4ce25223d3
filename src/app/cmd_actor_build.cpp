// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunActorBuild(const Args&) { throw Failure("'actor build' is not built yet"); }
}  // namespace omokage
