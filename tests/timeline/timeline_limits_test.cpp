// What a timeline may ask for: a format line, an output inside its folder and of a kind
// render writes, easings and frame sizes whose values stay finite and encodable.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "timeline/easing.h"
#include "timeline/output_name.h"
#include "timeline/timeline.h"

namespace omokage {
namespace {

const std::string kHead = "format: omokage-timeline/1\nactor: builtin:synthetic\n";
const std::string kKeyframes = "keyframes:\n  - {time: 0}\n";

void ExpectError(const std::string& text, int line, int column, const std::string& words) {
  try {
    ParseTimeline(text, "dir/t.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, "dir/t.yaml") << e.what();
    EXPECT_EQ(e.loc().line, line) << e.what();
    EXPECT_EQ(e.loc().column, column) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(TimelineLimits, TheFormatLineIsRequired) {
  ExpectError("actor: builtin:synthetic\n" + kKeyframes, 1, 1, "missing the 'format:' key");
}

TEST(TimelineLimits, OutputStaysInTheTimelinesFolder) {
  EXPECT_EQ(ParseTimeline(kHead + "output: out/a.mp4\n" + kKeyframes, "dir/t.yaml").output,
            "dir/out/a.mp4");
  EXPECT_EQ(ParseTimeline(kHead + "output: out/../b.MP4\n" + kKeyframes, "dir/t.yaml").output,
            "dir/b.MP4");
  for (const std::string out : {"../x.mp4", "/tmp/x.mp4", "a/../../x.mp4"}) {
    ExpectError(kHead + "output: " + out + "\n" + kKeyframes, 3, 9,
                "outside the timeline's folder");
  }
}

TEST(TimelineLimits, OutputIsAKindRenderWritesByName) {
  for (const std::string out : {"out.png", "out", "out.mp4.txt", "out.avi", "out%d.mp4",
                                "frames/%d", "f%d/%d.png", "%d%d.png"}) {
    ExpectError(kHead + "output: '" + out + "'\n" + kKeyframes, 3, 9,
                "is not a kind of output render writes; name it .mp4 (H.264), .mov");
  }
  EXPECT_TRUE(IsVideoFileName("a/b.mp4"));
  EXPECT_FALSE(IsVideoFileName("a.mp4/b"));
  EXPECT_EQ(ParseTimeline(kHead + "output: out/%05d.png\n" + kKeyframes, "dir/t.yaml").output,
            "dir/out/%05d.png");
  EXPECT_EQ(ParseTimeline(kHead + "output: a.MOV\n" + kKeyframes, "t.yaml").output, "a.MOV");
}

TEST(TimelineLimits, OutputKindsByName) {
  EXPECT_EQ(OutputKindOfName("a/b.mp4"), OutputKind::kMp4);
  EXPECT_EQ(OutputKindOfName("b.Mov"), OutputKind::kMov);
  EXPECT_EQ(OutputKindOfName("b.webm"), OutputKind::kWebm);
  EXPECT_EQ(OutputKindOfName("frames/%05d.png"), OutputKind::kPngFrames);
  EXPECT_EQ(OutputKindOfName("100%.mp4"), OutputKind::kMp4);  // a '%' alone is a character
  for (const std::string name : {"a.avi", "a.png", "%d", "a%d.jpg", "a%d.mp4", "%x.png", "%-5d.png",
                                 "%10d.png", "a%d/b.png", "a.mp4/"}) {
    EXPECT_EQ(OutputKindOfName(name), std::nullopt) << name;
  }
  const auto pattern = ParseFramePattern("out/take%%1-%04d.PNG");
  ASSERT_TRUE(pattern);
  EXPECT_EQ(pattern->folder, "out");
  EXPECT_EQ(pattern->FileName(7), "take%1-0007.PNG");
  EXPECT_EQ(pattern->FileName(123456), "take%1-123456.PNG");
  EXPECT_EQ(ParseFramePattern("%d.png")->Path(42), "./42.png");
  EXPECT_EQ(ParseFramePattern("f/%5d.png")->FileName(3), "00003.png");
  EXPECT_TRUE(HasAlpha(OutputKind::kMov) && HasAlpha(OutputKind::kWebm) &&
              HasAlpha(OutputKind::kPngFrames));
  EXPECT_FALSE(HasAlpha(OutputKind::kMp4));
}

TEST(TimelineLimits, BackgroundNoneSetsNoColours) {
  const Timeline t = ParseTimeline(kHead + "background: none\n" + kKeyframes, "t.yaml");
  EXPECT_TRUE(t.background_none);
  EXPECT_FALSE(ParseTimeline(kHead + kKeyframes, "t.yaml").background_none);
  ExpectError(kHead + "background: none\nkeyframes:\n  - {time: 0, background: '#102030'}\n", 5, 27,
              "the timeline's background is none (dir/t.yaml:3:13), so a keyframe cannot set");
}

TEST(TimelineLimits, FramesBeyondH264sLargestLevelAreRefused) {
  ExpectError(kHead + "video: {width: 8192, height: 8192}\n" + kKeyframes, 3, 8,
              "262144 macroblocks, more than H.264 codes (139264");
  EXPECT_NO_THROW(ParseTimeline(kHead + "video: {width: 8192, height: 4352}\n" + kKeyframes, "t"));
}

TEST(TimelineLimits, CubicBezierValuesStayFinite) {
  ExpectError(kHead + "keyframes:\n  - {time: 0, ease: 'cubic-bezier(0.3, 1e308, 0.7, -1e308)'}\n",
              4, 21, "y1, y2 in [-10, 10]");
  // At the limit, every eased value is finite, however far it overshoots.
  const Easing far = Easing::Parse("cubic-bezier(0.3, 10, 0.7, -10)");
  for (int i = 0; i <= 1000; ++i) {
    const double y = far(i / 1000.0);
    ASSERT_TRUE(std::isfinite(y) && std::abs(y) < 10) << i;
  }
}

}  // namespace
}  // namespace omokage
