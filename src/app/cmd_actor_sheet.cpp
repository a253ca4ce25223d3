// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunActorSheet(const Args&) { throw Failure("'actor sheet' is not built yet"); }
}  // namespace omokage
