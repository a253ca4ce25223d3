// Independent pieces of work spread over the cores.
#pragma once

#include <cstddef>
#include <functional>

namespace omokage {

/// Calls body(0) .. body(count - 1), each once, on up to one thread per core (the
/// caller's among them), and returns when all are done. The first exception a call
/// throws is rethrown here, after the others have finished; no new call starts after it.
void ParallelFor(size_t count, const std::function<void(size_t)>& body);

}  // namespace omokage
