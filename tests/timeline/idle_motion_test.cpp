// Idle motion: the head sways and breathes by itself within stated bounds, smoothly, the
// same for a seed every time and otherwise for another, and `idle: off` (amount 0) leaves
// the keyframes exactly as they are.
#include "timeline/idle_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../common/located_error.h"
#include "timeline/timeline.h"
#include "timeline/timeline_sampler.h"

namespace omokage {
namespace {

const std::vector<std::string> kExpressions = {"neutral", "smiling"};
constexpr double kFps = 30;
constexpr int kMinute = 60 * 30;  // frames

// The header is three lines, so a body's first line is line 4.
Timeline Parse(const std::string& body) {
  return ParseTimeline(
      "format: omokage-timeline/1\nactor: builtin:synthetic\n"
      "video: {width: 640, height: 480, fps: 30}\n" +
          body,
      "t.yaml");
}

// A head held still by its keyframes: whatever moves is idle motion.
const char kHeld[] =
    "keyframes:\n  - {time: 0, yaw: 12, pitch: -3, roll: 2, offset: [5, -7]}\nduration: 60\n";

std::vector<FrameState> AMinuteOf(const TimelineSampler& s) {
  std::vector<FrameState> states;
  for (int i = 0; i < kMinute; ++i) states.push_back(s.At(i / kFps));
  return states;
}

struct Peaks {
  double yaw = 0, pitch = 0, roll = 0, rise = 0;
};

Peaks PeaksOf(const IdleMotion& idle) {
  Peaks p;
  for (int i = 0; i < kMinute; ++i) {
    const IdleOffset o = idle.At(i / kFps);
    p.yaw = std::max(p.yaw, std::abs(o.yaw));
    p.pitch = std::max(p.pitch, std::abs(o.pitch));
    p.roll = std::max(p.roll, std::abs(o.roll));
    p.rise = std::max(p.rise, std::abs(o.rise));
  }
  return p;
}

TEST(IdleMotionTest, TimelinesSwayByDefaultAroundTheirKeyframes) {
  const Timeline t = Parse(kHeld);
  EXPECT_EQ(t.idle.amount, 1);
  EXPECT_EQ(t.idle.seed, 0u);
  const TimelineSampler s(t, kExpressions);
  double widest = 0;
  for (const FrameState& st : AMinuteOf(s)) {
    widest = std::max(widest, std::abs(st.pose.yaw - 12));
    EXPECT_LE(std::abs(st.pose.yaw - 12), kIdleYawPeak + 1e-9);
    EXPECT_LE(std::abs(st.pose.pitch + 3), kIdlePitchPeak + 1e-9);
    EXPECT_LE(std::abs(st.pose.roll - 2), kIdleRollPeak + 1e-9);
    EXPECT_EQ(st.offset.x(), 5) << "breathing moves the head up and down only";
    EXPECT_LE(std::abs(st.offset.y() + 7), kIdleRisePeak * 480 + 1e-9);
  }
  EXPECT_GT(widest, 0.5 * kIdleYawPeak);
}

TEST(IdleMotionTest, OffAndAmountZeroGiveExactlyTheKeyframes) {
  for (const std::string idle : {"idle: off\n", "idle: {amount: 0, seed: 5}\n"}) {
    SCOPED_TRACE(idle);
    const Timeline t = Parse(idle + kHeld);
    EXPECT_EQ(t.idle.amount, 0);
    const TimelineSampler s(t, kExpressions);
    for (const FrameState& st : AMinuteOf(s)) {
      EXPECT_EQ(st.pose.yaw, 12);
      EXPECT_EQ(st.pose.pitch, -3);
      EXPECT_EQ(st.pose.roll, 2);
      EXPECT_EQ(st.offset.x(), 5);
      EXPECT_EQ(st.offset.y(), -7);
    }
  }
  // A moving timeline: the idle motion is exactly the difference from `idle: off`.
  const std::string turning =
      "keyframes:\n  - {time: 0, yaw: -30, ease: ease-in-out}\n"
      "  - {time: 4, yaw: 30, pitch: 10, offset: [0, 20]}\n";
  const Timeline on_t = Parse("idle: {seed: 4}\n" + turning),
                 off_t = Parse("idle: off\n" + turning);
  const TimelineSampler on(on_t, kExpressions), off(off_t, kExpressions);
  for (int i = 0; i <= 150; ++i) {
    const double time = i / kFps;
    const IdleOffset idle = on.IdleAt(time);
    EXPECT_NEAR(on.At(time).pose.yaw, off.At(time).pose.yaw + idle.yaw, 1e-12);
    EXPECT_NEAR(on.At(time).pose.pitch, off.At(time).pose.pitch + idle.pitch, 1e-12);
    EXPECT_NEAR(on.At(time).pose.roll, off.At(time).pose.roll + idle.roll, 1e-12);
    EXPECT_NEAR(on.At(time).offset.y(), off.At(time).offset.y() - idle.rise * 480, 1e-12);
    const IdleOffset none = off.IdleAt(time);
    EXPECT_EQ(none.yaw, 0);
    EXPECT_EQ(none.rise, 0);
  }
}

TEST(IdleMotionTest, ASeedMovesAlikeEveryTimeAndAnotherSeedOtherwise) {
  const Timeline a = Parse("idle: {amount: 1, seed: 7}\n" + std::string(kHeld));
  const Timeline b = Parse("idle: {amount: 1, seed: 7}\n" + std::string(kHeld));
  const Timeline c = Parse("idle: {amount: 1, seed: 8}\n" + std::string(kHeld));
  const std::vector<FrameState> first = AMinuteOf(TimelineSampler(a, kExpressions));
  const std::vector<FrameState> again = AMinuteOf(TimelineSampler(b, kExpressions));
  const std::vector<FrameState> other = AMinuteOf(TimelineSampler(c, kExpressions));
  double apart = 0;
  for (int i = 0; i < kMinute; ++i) {
    EXPECT_EQ(first[i].pose.yaw, again[i].pose.yaw);  // bit for bit
    EXPECT_EQ(first[i].pose.pitch, again[i].pose.pitch);
    EXPECT_EQ(first[i].pose.roll, again[i].pose.roll);
    EXPECT_EQ(first[i].offset.y(), again[i].offset.y());
    apart = std::max(apart, std::abs(first[i].pose.yaw - other[i].pose.yaw));
  }
  EXPECT_GT(apart, 0.5) << "seed 8 sways as seed 7 does";
  // A time alone decides its motion: sampled out of order, or by a fresh sampler, the same.
  const TimelineSampler late(a, kExpressions);
  EXPECT_EQ(late.At(41.3).pose.yaw, TimelineSampler(b, kExpressions).At(41.3).pose.yaw);
}

TEST(IdleMotionTest, AMinuteStaysWithinTheStatedBoundsAndComesNearThem) {
  for (std::uint64_t seed : {0, 1, 7, 12345, 2147483647}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Peaks p = PeaksOf(IdleMotion(seed, 1));
    std::printf(
        "seed %10llu: peak yaw %.3f, pitch %.3f, roll %.3f degrees, rise %.5f of the "
        "height\n",
        static_cast<unsigned long long>(seed), p.yaw, p.pitch, p.roll, p.rise);
    EXPECT_LE(p.yaw, kIdleYawPeak + 1e-9);
    EXPECT_LE(p.pitch, kIdlePitchPeak + 1e-9);
    EXPECT_LE(p.roll, kIdleRollPeak + 1e-9);
    EXPECT_LE(p.rise, kIdleRisePeak + 1e-12);
    // "About 1-2 degrees" of sway and a fraction of a percent of breathing, never nothing.
    EXPECT_GE(p.yaw, 0.6 * kIdleYawPeak);
    EXPECT_GE(p.pitch, 0.6 * kIdlePitchPeak);
    EXPECT_GE(p.roll, 0.6 * kIdleRollPeak);
    EXPECT_GE(p.rise, 0.95 * kIdleRisePeak);  // one wave: it reaches its crest every breath
  }
  // The amount scales every offset.
  const IdleMotion one(3, 1), more(3, 2.5);
  for (double time : {0.0, 1.7, 33.3}) {
    EXPECT_NEAR(more.At(time).yaw, 2.5 * one.At(time).yaw, 1e-12);
    EXPECT_NEAR(more.At(time).rise, 2.5 * one.At(time).rise, 1e-15);
  }
}

TEST(IdleMotionTest, MotionIsSmoothWithoutJumpsAndBreathesAboutEveryFourSeconds) {
  for (double amount : {1.0, kIdleMaxAmount}) {
    const IdleMotion idle(11, amount);
    double fastest = 0, sharpest = 0;
    int breaths = 0;  // upward crossings of the rest height
    IdleOffset before = idle.At(-2 / kFps), last = idle.At(-1 / kFps);
    for (int i = 0; i < kMinute; ++i) {
      const IdleOffset now = idle.At(i / kFps);
      for (auto angle : {&IdleOffset::yaw, &IdleOffset::pitch, &IdleOffset::roll}) {
        fastest = std::max(fastest, std::abs(now.*angle - last.*angle) * kFps);
        sharpest = std::max(sharpest,
                            std::abs(now.*angle - 2 * last.*angle + before.*angle) * kFps * kFps);
      }
      if (last.rise < 0 && now.rise >= 0) ++breaths;
      before = last;
      last = now;
    }
    std::printf(
        "amount %.0f: fastest %.3f degrees/s, sharpest %.3f degrees/s^2, %d breaths a "
        "minute\n",
        amount, fastest, sharpest, breaths);
    EXPECT_LE(fastest, amount * kIdleMaxDegreesPerSecond);
    EXPECT_LE(sharpest, amount * 2.0) << "no jolts: the speed changes gently";
    EXPECT_GE(breaths, 13);
    EXPECT_LE(breaths, 17);
  }
}

// The eyes' saccades: quick jumps (kSaccadeSeconds) to points within the stated bounds,
// about one a slot and never two within 0.4 slots, held still between; scaled by the
// amount, set by the seed, and added to the timeline's gaze.
TEST(IdleMotionTest, TheEyesJumpNowAndThenAndHoldStillBetween) {
  constexpr double kStep = 0.002;  // seconds: several samples inside every jump
  for (std::uint64_t seed : {0, 9, 2147483647}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const IdleMotion idle(seed, 1);
    int jumps = 0;
    double last_jump = -1, closest = 1e9, widest_yaw = 0, widest_pitch = 0;
    IdleOffset last = idle.At(0);
    EXPECT_EQ(last.gaze_yaw, 0);  // the first jump comes after the video's first frame
    for (int i = 1; i * kStep <= 60; ++i) {
      const IdleOffset now = idle.At(i * kStep);
      widest_yaw = std::max(widest_yaw, std::abs(now.gaze_yaw));
      widest_pitch = std::max(widest_pitch, std::abs(now.gaze_pitch));
      const bool moving = now.gaze_yaw != last.gaze_yaw || now.gaze_pitch != last.gaze_pitch;
      if (moving && i * kStep - last_jump > kSaccadeSeconds + kStep) {  // a new jump begins
        if (last_jump >= 0) closest = std::min(closest, i * kStep - last_jump);
        last_jump = i * kStep;
        ++jumps;
      }
      if (moving) {
        EXPECT_LE(i * kStep - last_jump, kSaccadeSeconds + kStep);  // quick
      }
      last = now;
    }
    std::printf("%d saccades a minute, at least %.2f s apart, up to %.2f and %.2f degrees\n", jumps,
                closest, widest_yaw, widest_pitch);
    EXPECT_GE(jumps, 30);  // about 60 / 1.6
    EXPECT_LE(jumps, 38);
    EXPECT_GE(closest, 0.4 * kSaccadeSlot - kStep);
    EXPECT_LE(widest_yaw, kSaccadeYawPeak);
    EXPECT_LE(widest_pitch, kSaccadePitchPeak);
    EXPECT_GE(widest_yaw, 0.8 * kSaccadeYawPeak);
  }
  const IdleMotion one(4, 1), two(4, 2), other(5, 1);
  EXPECT_NEAR(two.At(20.5).gaze_yaw, 2 * one.At(20.5).gaze_yaw, 1e-12);
  EXPECT_NE(other.At(20.5).gaze_yaw, one.At(20.5).gaze_yaw);
  // In a timeline they are added to the keyframes' gaze (and held at its limits).
  const Timeline looking = Parse("idle: {seed: 4}\nkeyframes:\n  - {time: 0, gaze: [10, -5]}\n");
  const TimelineSampler sampler(looking, kExpressions);
  for (double time : {0.0, 3.3, 20.5}) {
    const IdleOffset idle = sampler.IdleAt(time);
    EXPECT_NEAR(sampler.At(time).gaze.x(), 10 + idle.gaze_yaw, 1e-12);
    EXPECT_NEAR(sampler.At(time).gaze.y(), -5 + idle.gaze_pitch, 1e-12);
  }
}

TEST(IdleMotionTest, BadIdleValuesAreRefusedWhereTheyAreWritten) {
  const std::string kf = "keyframes:\n  - {time: 0}\n";
  const struct {
    std::string idle;
    int column;
    std::string words;
  } cases[] = {
      {"idle: {amount: -1}", 16,
       "idle amount (1 natural, 0 none) is -1; it must be between 0 and 5"},
      {"idle: {amount: 6}", 16, "between 0 and 5"},
      {"idle: {amount: .nan}", 16, "idle amount (1 natural, 0 none) is NaN"},
      {"idle: {amount: lots}", 16, "must be a number, got 'lots'"},
      {"idle: {amount: [1]}", 16, "must be a number"},
      {"idle: {amont: 1}", 8, "did you mean 'amount'"},
      {"idle: {seed: 1.5}", 14, "idle seed must be a whole number from 0 to 2147483647, got '1.5'"},
      {"idle: {seed: -3}", 14, "whole number"},
      {"idle: {nods: 3}", 14, "idle nods must be true or false, got '3'"},
      {"idle: {nod: true}", 8, "did you mean 'nods'"},
      {"idle: sometimes", 7, "idle is `on`, `off` or `{amount: A, seed: N, nods: true}`"},
      {"idle: [1, 2]", 7, "idle is `on`, `off`"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.idle);
    try {
      Parse(c.idle + "\n" + kf);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      testing::ExpectLocated(e, "t.yaml", 4, c.column, c.words);
    }
  }
  EXPECT_EQ(Parse("idle: on\n" + kf).idle.amount, 1);
  EXPECT_FALSE(Parse("idle: on\n" + kf).idle.nods);
  EXPECT_TRUE(Parse("idle: {nods: true}\n" + kf).idle.nods);
  EXPECT_EQ(Parse("idle: {amount: 5, seed: 2147483647}\n" + kf).idle.amount, 5);
}

}  // namespace
}  // namespace omokage
