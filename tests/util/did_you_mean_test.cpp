#include "util/did_you_mean.h"

#include <gtest/gtest.h>

namespace omokage {
namespace {

TEST(DidYouMean, ClosestWhenCloseEnough) {
  const std::vector<std::string> keys = {"format", "name", "points", "triangles", "stable"};
  EXPECT_EQ(DidYouMean("pionts", keys), "points");
  EXPECT_EQ(DidYouMean("triangle", keys), "triangles");
  EXPECT_EQ(DidYouMean("stabel", keys), "stable");
  EXPECT_EQ(DidYouMean("points", keys), "points");
  EXPECT_EQ(DidYouMean("completely-different", keys), "");
  EXPECT_EQ(DidYouMean("x", {}), "");
}

TEST(DidYouMean, EveryOneEditTypoOfEveryKeyIsFound) {
  const std::vector<std::string> keys = {"expression", "reference", "views", "image"};
  for (const std::string& key : keys) {
    for (size_t i = 0; i < key.size(); ++i) {
      std::string dropped = key;
      dropped.erase(i, 1);
      EXPECT_EQ(DidYouMean(dropped, keys), key) << dropped;
      std::string changed = key;
      changed[i] = changed[i] == 'q' ? 'z' : 'q';
      EXPECT_EQ(DidYouMean(changed, keys), key) << changed;
    }
  }
}

}  // namespace
}  // namespace omokage
