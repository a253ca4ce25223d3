// PLACEHOLDER: replaced by the real command.
#include "app/commands.h"
#include "util/error.h"

namespace omokage {
int RunActorSynth(const Args&) { throw Failure("'actor synth' is not built yet"); }
}  // namespace omokage
