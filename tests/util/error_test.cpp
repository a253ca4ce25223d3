#include "util/error.h"

#include <gtest/gtest.h>

#include <sstream>

namespace omokage {
namespace {

TEST(FileLoc, PrintsWhatIsKnown) {
  EXPECT_EQ((FileLoc{"a.yaml", 3, 7}).ToString(), "a.yaml:3:7");
  EXPECT_EQ((FileLoc{"a.yaml", 3, 0}).ToString(), "a.yaml:3");
  EXPECT_EQ((FileLoc{"a.yaml", 0, 7}).ToString(), "a.yaml");
  EXPECT_EQ(FileLoc{}.ToString(), "");
  std::ostringstream out;
  out << FileLoc{"b.pts", 1, 2};
  EXPECT_EQ(out.str(), "b.pts:1:2");
}

TEST(InputError, LocatedMessage) {
  const InputError e(FileLoc{"a.yaml", 2, 5}, "bad; fix it");
  EXPECT_STREQ(e.what(), "a.yaml:2:5: bad; fix it");
  EXPECT_EQ(e.detail(), "bad; fix it");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_STREQ(InputError("plain").what(), "plain");
}

TEST(InputError, WithFileIfMissingKeepsAnExistingFile) {
  const InputError bare("coplanar; move one");
  const InputError located = bare.WithFileIfMissing(FileLoc{"actor.yaml", 5, 1});
  EXPECT_STREQ(located.what(), "actor.yaml:5:1: coplanar; move one");
  const InputError again = located.WithFileIfMissing(FileLoc{"other.yaml", 9, 9});
  EXPECT_STREQ(again.what(), "actor.yaml:5:1: coplanar; move one");
}

}  // namespace
}  // namespace omokage
