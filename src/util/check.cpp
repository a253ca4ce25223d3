#include "util/check.h"

namespace omokage {

void FailCheck(const char* condition, const char* file, int line, const std::string& what) {
  throw InternalError("internal error (a bug in omokage; please report it): " + std::string(file) +
                      ":" + std::to_string(line) + ": " + what + " (check '" + condition +
                      "' failed)");
}

}  // namespace omokage
