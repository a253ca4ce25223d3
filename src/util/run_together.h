// A few threads working on one job at the same time, for work too short to pay for
// starting threads each time (a frame of synthesis takes well under a millisecond).
#pragma once

#include <functional>

namespace omokage {

/// Calls work(0) .. work(n - 1) at the same time, n = threads but at most one per core:
/// work(0) on the calling thread, the others on helper threads that the calling thread
/// keeps, idle, for its later calls. Returns when all calls are done; the first
/// exception one threw is rethrown here. n <= 1 calls work(0) alone. Not reentrant:
/// work must not call it.
void RunTogether(int threads, const std::function<void(int)>& work);

/// The n of RunTogether(threads, ...): for work that shares itself out by the number
/// of threads that run it.
int RunTogetherWidth(int threads);

}  // namespace omokage
