// Internal invariants, apart from the two kinds of error users see (util/error.h): a
// failed OMOKAGE_CHECK is a bug in omokage, never bad input, so it must not be reported
// as an InputError that asks the user to fix a file.
#pragma once

#include <stdexcept>
#include <string>

namespace omokage {

/// A broken internal invariant (exit status 1, like a Failure), naming the source line.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws the InternalError of OMOKAGE_CHECK.
[[noreturn]] void FailCheck(const char* condition, const char* file, int line,
                            const std::string& what);

}  // namespace omokage

/// Throws InternalError when `condition` is false; `what` says what the caller broke.
#define OMOKAGE_CHECK(condition, what)                                            \
  do {                                                                            \
    if (!(condition)) ::omokage::FailCheck(#condition, __FILE__, __LINE__, what); \
  } while (false)
