// A sweep's section read and its variations made: values from lists and ranges by
// seed, every combination without a count, and located errors for bad sweeps.
#include "timeline/sweep.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "../common/located_error.h"

namespace omokage {
namespace {

// Lines 1-9: a timeline; line 10 on: the sweep.
const std::string kTimeline =
    "format: omokage-timeline/1\n"                        // 1
    "actor: builtin:synthetic\n"                          // 2
    "video: {width: 64, height: 48, fps: 10}\n"           // 3
    "background: \"#102030\"\n"                           // 4
    "keyframes:\n"                                        // 5
    "  - {time: 0, yaw: 0, expression: {neutral: 1}}\n"   // 6
    "  - {time: 1, yaw: 20, expression: {smiling: 1}}\n"  // 7
    "  - {time: 2, yaw: -20}\n"                           // 8
    "speech: [{time: 0.1, text: Hello, voice: en}]\n";    // 9

std::string WithSweep(const std::string& sweep) { return kTimeline + "sweep:\n" + sweep; }

const std::string kSweep = WithSweep(
    "  count: 20\n"
    "  seed: 5\n"
    "  variables:\n"
    "    amplitude: {paths: [keyframes.1.yaw, '-keyframes[2].yaw'], range: [5, 30]}\n"
    "    mood: {path: keyframes.1.expression, list: [{angry: 1}, {smiling: 0.5, neutral: 0.5}]}\n"
    "    line: {path: speech.0.text, list: [Hi, Good morning]}\n");

InputError ErrorOf(const std::string& text) {
  try {
    const Sweep sweep = ParseSweep(text, "s.yaml");
    for (int k = 0; k < sweep.count; ++k) MakeVariation(sweep, k);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

void ExpectError(const std::string& text, int line, int column, const std::string& words) {
  testing::ExpectLocated(ErrorOf(text), "s.yaml", line, column, words);
}

TEST(Sweep, VariationsTakeTheirValuesIntoTheTimeline) {
  const Sweep sweep = ParseSweep(kSweep, "s.yaml");
  EXPECT_EQ(sweep.count, 20);
  EXPECT_FALSE(sweep.grid);
  std::set<std::string> moods, lines;
  std::set<double> amplitudes;
  for (int k = 0; k < sweep.count; ++k) {
    const Variation v = MakeVariation(sweep, k);
    ASSERT_EQ(v.values.size(), 3u);
    const Timeline& t = v.timeline;
    const double a = *t.keyframes[1].yaw;
    EXPECT_GE(a, 5);
    EXPECT_LE(a, 30);
    EXPECT_EQ(*t.keyframes[2].yaw, -a) << "the negated path";
    EXPECT_EQ(v.values[0].value.as<double>(), a) << "the manifest's value is the timeline's";
    amplitudes.insert(a);
    const auto& mood = *t.keyframes[1].expression;
    moods.insert(mood.front().name);
    EXPECT_EQ(ShownValue(v.values[1].value),
              mood.size() == 1 ? "{angry: 1}" : "{smiling: 0.5, neutral: 0.5}");
    lines.insert(t.speech[0].text);
    EXPECT_EQ(t.speech[0].text, ShownValue(v.values[2].value));
    // What no variable names stays as written.
    EXPECT_EQ(*t.keyframes[0].yaw, 0);
    EXPECT_EQ(t.video.width, 64);
    EXPECT_EQ(*t.keyframes[0].background, Eigen::Vector3d(16, 32, 48));
  }
  EXPECT_EQ(amplitudes.size(), 20u) << "a range gives every variation its own number";
  EXPECT_EQ(moods, (std::set<std::string>{"angry", "smiling"}));
  EXPECT_EQ(lines, (std::set<std::string>{"Hi", "Good morning"}));
}

TEST(Sweep, TheSeedAloneDecides) {
  const Sweep a = ParseSweep(kSweep, "s.yaml");
  const Sweep b = ParseSweep(kSweep, "other.yaml");
  std::string reseeded = kSweep;
  reseeded.replace(reseeded.find("seed: 5"), 7, "seed: 6");
  const Sweep c = ParseSweep(reseeded, "s.yaml");
  int differing = 0;
  for (int k = 0; k < a.count; ++k) {
    const double ya = *MakeVariation(a, k).timeline.keyframes[1].yaw;
    EXPECT_EQ(ya, *MakeVariation(b, k).timeline.keyframes[1].yaw);
    // Variation k alone, as a machine rendering only it makes it.
    EXPECT_EQ(ya, *MakeVariation(a, k).timeline.keyframes[1].yaw);
    differing += ya != *MakeVariation(c, k).timeline.keyframes[1].yaw;
  }
  EXPECT_EQ(differing, a.count) << "another seed, other values";
}

TEST(Sweep, WithoutACountEveryCombinationInOrder) {
  const Sweep sweep =
      ParseSweep(WithSweep("  variables:\n"
                           "    yaw: {path: keyframes.1.yaw, range: [10, 30], step: 10}\n"
                           "    voice: {path: speech.0.voice, list: [en, de]}\n"),
                 "s.yaml");
  EXPECT_TRUE(sweep.grid);
  ASSERT_EQ(sweep.count, 6);
  const char* voices[] = {"en", "de"};
  for (int k = 0; k < 6; ++k) {
    const Variation v = MakeVariation(sweep, k);
    EXPECT_EQ(*v.timeline.keyframes[1].yaw, 10 + 10 * (k / 2)) << k;
    EXPECT_EQ(v.timeline.speech[0].voice, voices[k % 2]) << k;
  }
}

TEST(Sweep, ARangeWithAStepTakesOnlyItsSteps) {
  const Sweep sweep = ParseSweep(WithSweep("  count: 30\n  variables:\n"
                                           "    yaw: {path: keyframes.1.yaw, range: [-1, 1], "
                                           "step: 0.5}\n"),
                                 "s.yaml");
  std::set<double> seen;
  for (int k = 0; k < sweep.count; ++k)
    seen.insert(*MakeVariation(sweep, k).timeline.keyframes[1].yaw);
  EXPECT_EQ(seen, (std::set<double>{-1, -0.5, 0, 0.5, 1}));
}

TEST(Sweep, APlainTimelineIsNotASweepAndASweepIsNotAPlainTimeline) {
  EXPECT_FALSE(IsSweepText(kTimeline));
  EXPECT_TRUE(IsSweepText(kSweep));
  try {
    ParseTimeline(kSweep, "s.yaml");
    ADD_FAILURE() << "a sweep read as one timeline";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 11) << e.what();
    EXPECT_NE(std::string(e.what()).find("--variation K"), std::string::npos) << e.what();
  }
}

TEST(Sweep, PathsThatNameNoValueOfTheTimelineAreLocated) {
  ExpectError(WithSweep("  count: 2\n  variables:\n    y: {path: keyframes.1.yaww, list: [1]}\n"),
              13, 15, "has no 'yaww'; did you mean 'yaw'?");
  ExpectError(WithSweep("  count: 2\n  variables:\n    y: {path: keyframes.3.yaw, list: [1]}\n"),
              13, 15, "keyframes has 3 entries, so no [3]");
  ExpectError(WithSweep("  count: 2\n  variables:\n    y: {path: keyframes.2.pitch, list: [1]}\n"),
              13, 15, "write a value there first");
  ExpectError(WithSweep("  count: 2\n  variables:\n    y: {path: 'keyframes..yaw', list: [1]}\n"),
              13, 15, "has an empty key");
  ExpectError(WithSweep("  count: 2\n  variables:\n"
                        "    a: {path: keyframes.1.yaw, list: [1]}\n"
                        "    b: {path: 'keyframes[1].yaw', list: [2]}\n"),
              14, 15, "set by two variables");
}

TEST(Sweep, EmptyListsAndRangesAreLocated) {
  ExpectError(WithSweep("  count: 2\n  variables:\n    y: {path: keyframes.1.yaw, list: []}\n"), 13,
              38, "empty list");
  ExpectError(WithSweep("  count: 2\n  variables:\n"
                        "    y: {path: keyframes.1.yaw, range: [30, 5]}\n"),
              13, 39, "is empty: its low end is above its high end");
  ExpectError(WithSweep("  count: 2\n  variables: {}\n"), 12, 14, "needs `variables:`");
}

TEST(Sweep, MoreVariationsThanTheMaximumAreRefused) {
  ExpectError(
      WithSweep("  count: 10001\n  variables:\n    y: {path: keyframes.1.yaw, list: [1]}\n"), 11,
      10, "more than the 10000 variations");
  ExpectError(WithSweep("  variables:\n"
                        "    a: {path: keyframes.1.yaw, range: [0, 10], step: 0.01}\n"
                        "    b: {path: keyframes.2.yaw, range: [0, 10], step: 0.01}\n"),
              12, 5, "every combination of these variables makes more than the 10000");
  ExpectError(WithSweep("  variables:\n    a: {path: keyframes.1.yaw, range: [0, 10]}\n"), 12, 5,
              "give it a `step`, or give the sweep a `count`");
}

TEST(Sweep, UnknownKeysOfTheSweepAreLocated) {
  ExpectError(WithSweep("  cuont: 2\n  variables:\n    y: {path: keyframes.1.yaw, list: [1]}\n"),
              11, 3, "did you mean 'count'?");
  ExpectError(WithSweep("  count: 2\n  variables:\n    y: {path: keyframes.1.yaw, lsit: [1]}\n"),
              13, 32, "did you mean 'list'?");
}

// A value the timeline refuses is reported where the sweep wrote it: the list item, or
// the range a number came from.
TEST(Sweep, ValuesTheTimelineRefusesAreLocatedInTheSweep) {
  ExpectError(WithSweep("  count: 8\n  variables:\n"
                        "    y: {path: keyframes.1.yaw, list: [10, 200]}\n"),
              13, 43, "yaw is 200; it must be between -90 and 90");
  ExpectError(WithSweep("  count: 8\n  variables:\n"
                        "    y: {path: keyframes.1.yaw, range: [95, 99]}\n"),
              13, 39, "yaw is 9");
  ExpectError(WithSweep("  count: 8\n  variables:\n"
                        "    v: {path: speech.0.voice, list: [en, xx-nowhere]}\n"),
              13, 42, "xx-nowhere");
}

}  // namespace
}  // namespace omokage
