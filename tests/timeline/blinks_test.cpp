// Natural blinks and the blink channel: the rate and durations people have, the same
// blinks for a time however a video is cut, other blinks for another seed, and the
// keyframes' lids obeyed.
#include "timeline/blinks.h"

#include <gtest/gtest.h>

#include <string>

#include "timeline/timeline.h"
#include "timeline/timeline_sampler.h"

namespace omokage {
namespace {

const std::vector<std::string> kExpressions = {"neutral", "smiling"};

Timeline Parse(const std::string& body) {
  return ParseTimeline(
      "format: omokage-timeline/1\nactor: builtin:synthetic\n"
      "video: {width: 64, height: 48, fps: 30}\n" +
          body,
      "t.yaml");
}

TEST(BlinksTest, AMinuteHoldsFifteenToTwentyBlinksOfNaturalLengthApartFromEachOther) {
  for (std::uint64_t seed : {0, 1, 7, 12345}) {
    const std::vector<Blink> blinks = AutoBlinks(seed, 17).Between(0, 60);
    EXPECT_GE(blinks.size(), 15u) << seed;
    EXPECT_LE(blinks.size(), 20u) << seed;
    for (size_t i = 0; i < blinks.size(); ++i) {
      const Blink& b = blinks[i];
      EXPECT_GE(b.start, kFirstBlinkAfter);
      EXPECT_LT(b.closing, b.opening) << "the lids fall faster than they rise";
      EXPECT_GE(b.end() - b.start, 0.08);
      EXPECT_LE(b.end() - b.start, 0.4);
      if (i > 0) {
        EXPECT_GE(b.start - blinks[i - 1].end(), kMinBlinkGap - 1e-9);
      }
    }
  }
}

TEST(BlinksTest, APieceSeesTheBlinksOfTheWholeAndAnotherSeedOthers) {
  const AutoBlinks blinks(3, 17);
  const std::vector<Blink> whole = blinks.Between(0, 30);
  std::vector<Blink> pieces = blinks.Between(0, 10.5);
  for (const Blink& b : blinks.Between(10.5, 30)) {
    if (b.start > pieces.back().start) pieces.push_back(b);
  }
  ASSERT_EQ(pieces.size(), whole.size());
  for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(pieces[i].start, whole[i].start);
  const std::vector<Blink> other = AutoBlinks(4, 17).Between(0, 30);
  ASSERT_FALSE(other.empty());
  EXPECT_NE(other.front().start, whole.front().start);
}

TEST(BlinksTest, ABlinkClosesFullyThenOpens) {
  const Blink b{1.0, 0.1, 0.02, 0.15};
  EXPECT_EQ(b.AmountAt(0.99), 0);
  EXPECT_GT(b.AmountAt(1.05), 0.3);
  EXPECT_EQ(b.AmountAt(1.11), 1);
  EXPECT_GT(b.AmountAt(1.2), 0.3);
  EXPECT_EQ(b.AmountAt(1.28), 0);
}

TEST(BlinksTest, TimelinesBlinkByDefaultAndNotWhenSwitchedOff) {
  const Timeline t = Parse("keyframes:\n  - {time: 0}\nduration: 20\n");
  EXPECT_TRUE(t.blink.automatic);
  const TimelineSampler on(t, kExpressions);
  const std::vector<Blink> blinks = on.AutoBlinksBetween(0, 20);
  ASSERT_GE(blinks.size(), 4u);
  const Blink& b = blinks[1];
  EXPECT_EQ(on.At(b.start + b.closing + 0.5 * b.closed).blink, 1);
  EXPECT_EQ(on.At(b.end() + 0.05).blink, 0);

  const Timeline off = Parse("blink: off\nkeyframes:\n  - {time: 0}\n");
  const TimelineSampler still(off, kExpressions);
  EXPECT_TRUE(still.AutoBlinksBetween(0, 20).empty());
  EXPECT_EQ(still.At(b.start + b.closing).blink, 0);

  const Timeline seeded = Parse("blink: {seed: 9, per_minute: 30}\nkeyframes:\n  - {time: 0}\n");
  const TimelineSampler fast(seeded, kExpressions);
  EXPECT_GT(fast.AutoBlinksBetween(0, 60).size(), 25u);
  EXPECT_NE(fast.AutoBlinksBetween(0, 60).front().start, on.AutoBlinksBetween(0, 60).front().start);
}

TEST(BlinksTest, KeyframesSetTheLidsAndNaturalBlinksKeepClearOfThem) {
  const Timeline t = Parse(
      "keyframes:\n  - {time: 0}\n  - {time: 10, blink: 0}\n  - {time: 11, blink: 1}\n"
      "  - {time: 20, blink: 0}\nduration: 40\n");
  const TimelineSampler s(t, kExpressions);
  EXPECT_NEAR(s.At(10.5).blink, 0.5, 1e-9);
  EXPECT_EQ(s.At(11).blink, 1);
  for (const Blink& b : s.AutoBlinksBetween(0, 40)) {
    EXPECT_TRUE(b.end() <= 10 - 0.5 * kMinBlinkGap || b.start >= 20 + 0.5 * kMinBlinkGap)
        << "a blink at " << b.start << " s while the keyframes move the lids";
  }
  EXPECT_FALSE(s.AutoBlinksBetween(0, 9).empty());
  EXPECT_FALSE(s.AutoBlinksBetween(21, 40).empty());
}

TEST(BlinksTest, BadBlinkValuesAreRefusedWhereTheyAreWritten) {
  for (const std::string& bad :
       {std::string("blink: sometimes\nkeyframes:\n  - {time: 0}\n"),
        std::string("blink: {seed: 1, rate: 3}\nkeyframes:\n  - {time: 0}\n"),
        std::string("keyframes:\n  - {time: 0, blink: 1.5}\n")}) {
    try {
      Parse(bad);
      ADD_FAILURE() << "accepted:\n" << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().file, "t.yaml");
      EXPECT_GT(e.loc().line, 3) << e.what();
      EXPECT_NE(std::string(e.what()).find("blink"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace omokage
