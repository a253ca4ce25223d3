// The same input gives the same bytes: a timeline rendered twice, with a voice, and
// a still taken twice, are identical files (users diff outputs, caches key on them).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "render_cli.h"

namespace omokage {
namespace {

using testing::Bytes;
using DeterminismTest = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

const char kTalking[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 128, height: 128, fps: 12, preset: veryfast}
keyframes:
  - {time: 0, yaw: -20, expression: {neutral: 1}, ease: ease-in-out}
  - {time: 1.0, yaw: 15, pitch: 8, expression: {smiling: 0.5, neutral: 0.5}}
speech:
  - {time: 0.1, text: "Same words, same bytes.", voice: en}
)";

TEST_F(DeterminismTest, RenderingTwiceGivesByteIdenticalVideos) {
  const std::string timeline = Write("t.yaml", kTalking);
  const CommandResult first =
      RunOmokage("render " + timeline + " -o " + Path("a.mp4") + " --quiet");
  ASSERT_EQ(first.status, 0) << first.err;
  const CommandResult second =
      RunOmokage("render " + timeline + " -o " + Path("b.mp4") + " --quiet");
  ASSERT_EQ(second.status, 0) << second.err;
  const std::string a = Bytes(Path("a.mp4")), b = Bytes(Path("b.mp4"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the two renders differ (" << a.size() << " and " << b.size() << " bytes)";
}

TEST_F(DeterminismTest, StillsOfTheSameTimeAreByteIdentical) {
  const std::string timeline = Write("t.yaml", kTalking);
  for (const char* name : {"a.png", "b.png"}) {
    const CommandResult r = RunOmokage("still " + timeline + " --time 0.6 -o " + Path(name));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string a = Bytes(Path("a.png")), b = Bytes(Path("b.png"));
  ASSERT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b);
}

}  // namespace
}  // namespace omokage
