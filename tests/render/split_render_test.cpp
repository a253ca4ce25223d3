// A render spread over machines (tools/render-parallel.sh with GNU parallel, run here in
// local slots; tools/slurm-render.sbatch as a job array's tasks would run it) and
// joined by `omokage join` gives the frames of one render on one machine.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../video/mp4_probe.h"
#include "render_cli.h"

namespace omokage {
namespace {

using testing::Bytes;
using SplitRenderTest = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

// Lossless (crf 0), so that a piece's frames decode to exactly what was drawn, whatever
// the encoder did differently at the piece's start.
const char kTimeline[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 64, height: 64, fps: 10, crf: 0, preset: ultrafast}
keyframes:
  - {time: 0, yaw: -25, expression: {neutral: 1}}
  - {time: 2, yaw: 25, pitch: 10, expression: {smiling: 1}}
speech:
  - {time: 0.1, text: "One, two, three.", voice: en}
)";

// Runs a tool script in the test's folder with OMOKAGE set to the program under test.
int RunTool(const std::string& dir, const std::string& command) {
  return testing::RunShell("cd " + testing::ShellQuoted(dir) + " && OMOKAGE=" +
                           testing::OmokageCommand() + " " + command + " > tool.log 2>&1")
      .status;
}

std::string Tool(const std::string& name) {
  return std::string(OMOKAGE_SOURCE_DIR) + "/tools/" + name;
}

// The joined file decodes to the whole render's frames, at the same times.
void ExpectSameFrames(const std::string& whole_path, const std::string& joined_path) {
  const testing::ProbedVideo whole = testing::ProbeVideo(whole_path);
  const testing::ProbedVideo joined = testing::ProbeVideo(joined_path);
  ASSERT_EQ(whole.frames.size(), 20u);
  ASSERT_EQ(joined.frames.size(), whole.frames.size());
  for (size_t i = 0; i < whole.frames.size(); ++i) {
    EXPECT_NEAR(joined.frames[i].time, whole.frames[i].time, 1e-6) << "frame " << i;
    EXPECT_TRUE(joined.frames[i].bgr == whole.frames[i].bgr) << "frame " << i << " differs";
  }
  EXPECT_EQ(joined.streams, whole.streams) << "the voice and the lines come along";
  EXPECT_NEAR(joined.duration, whole.duration, 0.1);
}

TEST_F(SplitRenderTest, PiecesRenderedWithGnuParallelJoinIntoTheWholeRender) {
  ASSERT_EQ(std::system("command -v parallel > /dev/null"), 0)
      << "GNU parallel is missing: run tools/install-deps.sh";
  const std::string timeline = Write("t.yaml", kTimeline);
  ASSERT_EQ(RunOmokage("render " + timeline + " --quiet -o " + Path("whole.mp4")).status, 0);
  // Two local slots stand in for machines (--sshloginfile would name them).
  ASSERT_EQ(RunTool(dir_, Tool("render-parallel.sh") + " t.yaml joined.mp4 3 -- -j 2"), 0)
      << Bytes(Path("tool.log"));
  ExpectSameFrames(Path("whole.mp4"), Path("joined.mp4"));
  EXPECT_FALSE(std::filesystem::exists(Path("joined.mp4.pieces"))) << "the pieces are removed";
}

TEST_F(SplitRenderTest, SlurmArrayTasksJoinIntoTheWholeRender) {
  const std::string timeline = Write("t.yaml", kTimeline);
  ASSERT_EQ(RunOmokage("render " + timeline + " --quiet -o " + Path("whole.mp4")).status, 0);
  // What sbatch --array=0-3 runs, one task after another.
  for (int task = 0; task < 4; ++task) {
    ASSERT_EQ(RunTool(dir_, "SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                                " SLURM_ARRAY_TASK_COUNT=4 bash " + Tool("slurm-render.sbatch") +
                                " t.yaml joined.mp4"),
              0)
        << Bytes(Path("tool.log"));
  }
  const CommandResult r =
      RunOmokage("join " + Path("joined.mp4.pieces/00000.mp4") + " " +
                 Path("joined.mp4.pieces/00001.mp4") + " " + Path("joined.mp4.pieces/00002.mp4") +
                 " " + Path("joined.mp4.pieces/00003.mp4") + " -o " + Path("joined.mp4"));
  ASSERT_EQ(r.status, 0) << r.err;
  ExpectSameFrames(Path("whole.mp4"), Path("joined.mp4"));
}

TEST_F(SplitRenderTest, ASweepSpreadWithGnuParallelIsTheSweepRenderedInOneProcess) {
  const std::string sweep =
      Write("s.yaml", std::string(kTimeline) +
                          "sweep:\n  count: 2\n  variables:\n"
                          "    turn: {path: keyframes.1.yaw, range: [0, 30]}\n");
  ASSERT_EQ(RunOmokage("render " + sweep + " --quiet -o " + Path("one/%d.mp4")).status, 0);
  ASSERT_EQ(RunTool(dir_, Tool("render-parallel.sh") + " s.yaml -- -j 2"), 0)
      << Bytes(Path("tool.log"));
  for (const char* name : {"0.mp4", "1.mp4", "0.jsonl", "1.jsonl"}) {
    const std::string one = Bytes(Path(std::string("one/") + name));
    ASSERT_GT(one.size(), 100u) << name;
    EXPECT_TRUE(one == Bytes(Path(std::string("s/00") + name))) << name << " differs";
  }
  EXPECT_TRUE(std::filesystem::exists(Path("s/manifest.jsonl")));
}

TEST_F(SplitRenderTest, PiecesOfDifferentRendersAreNotJoined) {
  const std::string timeline = Write("t.yaml", kTimeline);
  ASSERT_EQ(RunOmokage("render " + timeline + " --quiet --frames 0:10 -o " + Path("a.mp4")).status,
            0);
  ASSERT_EQ(RunOmokage("render " + timeline + " --quiet --frames 10: --crf 30 -o " + Path("b.mp4"))
                .status,
            0);
  const CommandResult r =
      RunOmokage("join " + Path("a.mp4") + " " + Path("b.mp4") + " -o " + Path("ab.mp4"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("b.mp4: this piece's encoder settings (its codec headers) differs"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("ab.mp4")));
}

}  // namespace
}  // namespace omokage
