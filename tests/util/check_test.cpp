#include "util/check.h"

#include <gtest/gtest.h>

#include <string>

#include "util/error.h"

namespace omokage {
namespace {

TEST(Check, PassingCheckDoesNothing) { EXPECT_NO_THROW(OMOKAGE_CHECK(1 + 1 == 2, "sums")); }

// A broken invariant is a bug: neither bad input (exit 2) nor a run's failure, and its
// message names the source line and the condition, not a file of the user's.
TEST(Check, FailingCheckIsAnInternalErrorNamingTheSourceLine) {
  try {
    OMOKAGE_CHECK(2 < 1, "two is not below one");
    FAIL() << "no exception";
  } catch (const InputError&) {
    FAIL() << "an internal check must not be reported as bad input";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("internal error"), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cpp:"), std::string::npos) << what;
    EXPECT_NE(what.find("two is not below one"), std::string::npos) << what;
    EXPECT_NE(what.find("'2 < 1'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace omokage
