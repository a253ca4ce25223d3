#include "timeline/timeline.h"

#include <gtest/gtest.h>

#include <string>

#include "../common/located_error.h"
#include "timeline/timeline_sampler.h"
#include "timeline/video_length.h"

namespace omokage {
namespace {

const std::vector<std::string> kExpressions = {"neutral", "smiling", "angry"};

std::string Header() {
  return "format: omokage-timeline/1\nactor: builtin:synthetic\n"
         "video: {width: 64, height: 48, fps: 10}\n";
}

// The error ParseTimeline (then binding to kExpressions) gives for `text`.
InputError ErrorOf(const std::string& text) {
  try {
    const Timeline t = ParseTimeline(text, "t.yaml");
    const TimelineSampler sampler(t, kExpressions);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

void ExpectError(const std::string& text, int line, int column, const std::string& words) {
  testing::ExpectLocated(ErrorOf(text), "t.yaml", line, column, words);
}

TEST(TimelineTest, ParsesTheContractExample) {
  const Timeline t = ParseTimeline(R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 640, height: 480, fps: 25, crf: 20, preset: fast}
output: out/demo.mp4
keyframes:
  - time: 0.0
    yaw: -30
    expression: {neutral: 1}
    ease: ease-in-out
  - time: 2.0
    yaw: 30
    pitch: 10
    expression: {smiling: 0.5, neutral: 0.5}
)",
                                   "dir/t.yaml");
  EXPECT_EQ(t.actor, "builtin:synthetic");
  EXPECT_EQ(t.video.width, 640);
  EXPECT_EQ(t.video.height, 480);
  EXPECT_EQ(t.video.fps, 25);
  EXPECT_EQ(t.video.crf, 20);
  EXPECT_EQ(t.video.preset, "fast");
  EXPECT_EQ(t.output, "dir/out/demo.mp4");  // relative to the timeline
  ASSERT_EQ(t.keyframes.size(), 2u);
  EXPECT_EQ(VideoLength(t, 0).seconds(), 2.0);
  EXPECT_EQ(VideoLength(t, 0).FrameCount(), 50);

  const TimelineSampler s(t, kExpressions);
  const Easing in_out = Easing::Parse("ease-in-out");
  const FrameState mid = s.At(0.5);
  // The example says nothing of idle motion, so it sways on top of the keyframes.
  EXPECT_NEAR(mid.pose.yaw - s.IdleAt(0.5).yaw, -30 + 60 * in_out(0.25), 1e-9);
  EXPECT_NEAR(mid.pose.pitch - s.IdleAt(0.5).pitch, 10, 1e-12);  // one keyframe sets pitch: held
  EXPECT_NEAR(mid.expression_weights.sum(), 1, 1e-12);
  EXPECT_NEAR(s.At(2).expression_weights[1], 0.5, 1e-12);
  EXPECT_NEAR(s.At(5).pose.yaw - s.IdleAt(5).yaw, 30, 1e-12);  // held after the last keyframe
}

TEST(TimelineTest, ChannelsInterpolateBetweenTheKeyframesThatSetThem) {
  // Without idle motion, so that the angles are the keyframes' exactly.
  const Timeline t = ParseTimeline(Header() + R"(idle: off
keyframes:
  - {time: 0, yaw: 0, expression: {neutral: 1}}
  - {time: 1, pitch: 10}
  - {time: 2, yaw: 20, expression: {angry: 2}}
  - {time: 4, roll: 5, texture: angry}
)",
                                   "t.yaml");
  const TimelineSampler s(t, kExpressions);
  EXPECT_NEAR(s.At(1).pose.yaw, 10, 1e-12);  // not reset by the keyframe at 1
  EXPECT_EQ(s.At(0).pose.pitch, 10);         // held before its only keyframe
  EXPECT_NEAR(s.At(1).expression_weights[0], 0.5, 1e-12);
  EXPECT_NEAR(s.At(1).expression_weights[2], 0.5, 1e-12);  // {angry: 2} normalised to 1
  EXPECT_EQ(s.At(3).texture_expression, 2);  // held before its only keyframe, as all channels
  EXPECT_EQ(s.At(4).texture_expression, 2);
  EXPECT_EQ(s.At(3.9).pose.roll, 5);
}

TEST(TimelineTest, DefaultsWhenNothingIsSet) {
  const Timeline t = ParseTimeline(Header() + "keyframes:\n  - {time: 0}\n", "t.yaml");
  const TimelineSampler s(t, kExpressions);
  const FrameState st = s.At(0);
  EXPECT_EQ(t.idle.amount, 1);
  EXPECT_EQ(st.pose.yaw, s.IdleAt(0).yaw);  // angle 0, with idle motion on top
  EXPECT_NE(st.pose.yaw, 0);
  EXPECT_EQ(st.expression_weights, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(st.scale, 1);
  EXPECT_EQ(VideoLength(t, 0).FrameCount(), 1);
}

TEST(TimelineTest, DurationAndFrameTimes) {
  const Timeline t =
      ParseTimeline(Header() + "duration: 3.05\nkeyframes:\n  - {time: 1}\n", "t.yaml");
  const VideoLength length(t, 0);
  EXPECT_EQ(length.FrameCount(), 31);  // round(3.05 * 10)
  EXPECT_DOUBLE_EQ(t.FrameTime(7), 0.7);
  EXPECT_EQ(length.FrameAtTime(0.74), 7);
  EXPECT_EQ(length.FrameAtTime(0.76), 8);
  EXPECT_EQ(length.FrameAtTime(3.05), 30);  // the end of the video shows the last frame
  EXPECT_THROW(length.FrameAtTime(3.2), InputError);
  EXPECT_THROW(length.FrameAtTime(-0.1), InputError);
}

TEST(TimelineTest, SpeechPastTheLastKeyframeLengthensTheVideoUnlessADurationIsWritten) {
  const std::string keyframes = "keyframes:\n  - {time: 0}\n  - {time: 1.5}\n";
  const Timeline open = ParseTimeline(Header() + keyframes, "t.yaml");
  EXPECT_EQ(VideoLength(open, 0).seconds(), 1.5);
  EXPECT_EQ(VideoLength(open, 1.2).seconds(), 1.5);  // speech ends before the last keyframe
  const VideoLength extended(open, 2.34);
  EXPECT_EQ(extended.seconds(), 2.34);
  EXPECT_EQ(extended.FrameCount(), 23);  // round(23.4)
  EXPECT_EQ(extended.FrameAtTime(2.0), 20);
  EXPECT_EQ(extended.FrameAtTime(2.34), 22);
  EXPECT_THROW(extended.FrameAtTime(2.4), InputError);

  const Timeline fixed = ParseTimeline(Header() + "duration: 1.8\n" + keyframes, "t.yaml");
  const VideoLength cut(fixed, 2.34);  // the written duration cuts the speech
  EXPECT_EQ(cut.seconds(), 1.8);
  EXPECT_EQ(cut.FrameCount(), 18);
  EXPECT_THROW(cut.FrameAtTime(2.0), InputError);
}

TEST(TimelineTest, SpeechStartingAfterAWrittenDurationIsAnError) {
  const std::string h = Header() + "duration: 2\nkeyframes:\n  - {time: 0}\n";  // six lines
  ExpectError(h + "speech:\n  - {time: 0.5, text: hi}\n  - {time: 2, text: late}\n", 9, 5,
              "when the video has ended (duration 2 s at t.yaml:4:11)");
  EXPECT_NO_THROW(
      ParseTimeline(h + "speech:\n  - {time: 1.9, text: \"runs past the end\"}\n", "t.yaml"));
}

TEST(TimelineTest, FramingAndBackground) {
  // Without idle motion, whose breathing would move the offset.
  const Timeline t = ParseTimeline(Header() + R"(background: "#102030"
idle: off
keyframes:
  - {time: 0, scale: 1, offset: [0, 0]}
  - {time: 1, scale: 2, offset: [10, -20], background: [50, 60, 70]}
)",
                                   "t.yaml");
  const TimelineSampler s(t, kExpressions);
  const FrameState st = s.At(0.5);
  EXPECT_NEAR(st.scale, 1.5, 1e-12);
  EXPECT_NEAR(st.offset.x(), 5, 1e-12);
  EXPECT_NEAR(st.offset.y(), -10, 1e-12);
  EXPECT_NEAR(st.background[0], (16 + 50) / 2.0, 1e-12);
  EXPECT_NEAR(st.background[2], (48 + 70) / 2.0, 1e-12);
}

TEST(TimelineTest, ErrorsNameTheirPlaceAndTheFix) {
  const std::string h = Header();  // three lines
  ExpectError(h + "keyframs: []\n", 4, 1, "did you mean 'keyframes'");
  ExpectError(h + "keyframes:\n  - {time: 0, yaww: 3}\n", 5, 15, "did you mean 'yaw'");
  ExpectError(h + "keyframes:\n  - {time: 1}\n  - {time: 0.5}\n", 6, 12, "increasing time");
  ExpectError(h + "keyframes:\n  - {time: 0, expression: {happy: 1}}\n", 5, 28,
              "neutral, smiling, angry");
  ExpectError(h + "keyframes:\n  - {time: 0, expression: {smilng: 1}}\n", 5, 28,
              "did you mean 'smiling'");
  ExpectError(h + "keyframes:\n  - {time: 0, texture: angy}\n", 5, 24, "did you mean 'angry'");
  ExpectError(h + "keyframes:\n  - {time: 0, ease: bounce}\n", 5, 21, "cubic-bezier");
  ExpectError(h + "keyframes:\n  - {time: 0, ease: 'cubic-bezier(2, 0, 1, 1)'}\n", 5, 21, "[0, 1]");
  ExpectError(h + "keyframes:\n  - {time: -1}\n", 5, 12, "between 0 and");
  // A key twice: yaml-cpp would keep the first value and drop the second unseen.
  ExpectError(h + "keyframes:\n  - time: 0\n    yaw: 10\n    yaw: 20\n", 7, 5,
              "the key 'yaw' is given twice in this map (first on line 6)");
  ExpectError(h + "keyframes:\n  - {time: 0, expression: {smiling: 1, smiling: 0}}\n", 5, 40,
              "'smiling' is given twice");
  // An easing that overshoots far enough to turn the framing scale negative.
  ExpectError(h + "keyframes:\n  - {time: 0, scale: 0.5, ease: 'cubic-bezier(0.5, -10, 0.5, "
                  "-10)'}\n  - {time: 1, scale: 2}\n",
              5, 5, "carries the framing scale to -");
  ExpectError(h + "keyframes:\n  - {time: 0, expression: {neutral: 0}}\n", 5, 27, "sum to 0");
  ExpectError(h + "duration: -2\nkeyframes:\n  - {time: 0}\n", 4, 11, "between 0 and");
  ExpectError(h + "duration: 1\nkeyframes:\n  - {time: 2}\n", 4, 11, "last keyframe");
  const std::string base = "format: omokage-timeline/1\nactor: builtin:synthetic\n";
  const std::string kf = "keyframes:\n  - {time: 0}\n";
  ExpectError(base + "video: {width: 641, height: 480}\n" + kf, 3, 16, "even");
  ExpectError(base + "video: {width: -640}\n" + kf, 3, 16, "whole number from 16 to 8192");
  ExpectError(base + "video: {width: 640, height: 100000}\n" + kf, 3, 29, "from 16 to 8192");
  // The range the message gives is the one checked: 0 is refused, so it says 1.
  ExpectError(base + "video: {fps: 0}\n" + kf, 3, 14,
              "video fps (frames per second) is 0; it must be between 1 and 240");
  ExpectError(base + "video: {fps: 1000}\n" + kf, 3, 14, "between 1 and 240");
  ExpectError(base + "video: {fps: thirty}\n" + kf, 3, 14, "must be a number");
  ExpectError(base + "video: {crf: 60}\n" + kf, 3, 14, "from 0 to 51, got '60'");
  ExpectError(base + "video: {preset: quick}\n" + kf, 3, 17, "libx264 presets");
  ExpectError(base + "video: {preset: fsat}\n" + kf, 3, 17, "did you mean 'fast'");
  ExpectError(base + "vidoe: {}\n" + kf, 3, 1, "did you mean 'video'");
  ExpectError("format: omokage-timeline/2\n", 1, 9, "omokage-timeline/1");
  ExpectError("format: omokage-timeline/1\n" + kf, 1, 1, "actor");
  ExpectError(base, 1, 1, "no keyframes");
  ExpectError(base + "keyframes: [{time: 0}\n", 4, 1, "not valid YAML");
  ExpectError(base + "keyframes:\n  - time: 0\n    background: #123456\n", 5, 5, "quoted");
  ExpectError(base + "keyframes:\n  - time: 0\n    yaw:\n", 5, 5, "'yaw' has no value");
}

TEST(TimelineTest, EveryPrefixOfATimelineLoadsOrFailsCleanly) {
  const std::string text = Header() + R"(duration: 4
smooth: true
ease: ease-in-out
background: {colour: [10, 20, 30]}
keyframes:
  - time: 0
    yaw: -30
    expression: {neutral: 1, smiling: 0.5}
    texture: blend
  - {time: 2, yaw: 30, pitch: 10, ease: 'cubic-bezier(0.1, 0.7, 0.9, 0.3)', offset: [3, 4]}
  - {time: 4, roll: -5, scale: 1.2, background: "#abc"}
)";
  int loaded = 0;
  for (size_t n = 0; n <= text.size(); ++n) {
    try {
      const Timeline t = ParseTimeline(text.substr(0, n), "t.yaml");
      const TimelineSampler s(t, kExpressions);
      for (double time : {0.0, 1.0, 3.0}) {
        const FrameState st = s.At(time);
        ASSERT_TRUE(std::isfinite(st.pose.yaw));
        ASSERT_TRUE(st.expression_weights.allFinite());
      }
      ++loaded;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().file, "t.yaml") << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace omokage
