// The real `omokage render` and `still` commands, run as processes; their MP4s decoded
// with libav.
#include "render_cli.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "../video/mp4_probe.h"
#include "util/image_file.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

using RenderCliTest = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

const char kSmall[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 128, height: 128, fps: 10}
duration: 1.2
keyframes:
  - {time: 0, yaw: -25, expression: {neutral: 1}}
  - {time: 1.2, yaw: 25, pitch: 10, expression: {smiling: 1}}
)";

TEST_F(RenderCliTest, RendersTheFramesTheTimelineAsksFor) {
  const std::string timeline = Write("t.yaml", kSmall);
  const std::string out = (dir_ / "t.mp4").string();
  const CommandResult r = RunOmokage("render " + timeline + " -o " + out + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet
  const testing::ProbedVideo v = testing::ProbeVideo(out);
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pixel_format, "yuv420p");
  EXPECT_EQ(v.width, 128);
  EXPECT_EQ(v.height, 128);
  EXPECT_NEAR(v.duration, 1.2, 0.01);
  ASSERT_EQ(v.frames.size(), 12u);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(v.frames[k].time, k / 10.0, 1e-6);
  const auto boxes = testing::TopLevelBoxes(out);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_TRUE(moov != boxes.end() && mdat != boxes.end());
  EXPECT_LT(moov, mdat);
  // Frames differ as the head turns.
  EXPECT_LT(testing::Psnr(v.frames[0].bgr.data(), v.frames[11].bgr.data(), v.frames[0].bgr.size()),
            30);
  EXPECT_EQ(Files(), std::vector<std::string>{"t.mp4"});  // no temporary file left
}

TEST_F(RenderCliTest, StillEqualsTheDecodedFrame) {
  const std::string timeline = Write("t.yaml", kSmall);
  const std::string out = (dir_ / "t.mp4").string();
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + out + " --quiet --threads 2").status, 0);
  const testing::ProbedVideo v = testing::ProbeVideo(out);
  ASSERT_EQ(v.frames.size(), 12u);
  for (const auto& [time, frame] :
       std::vector<std::pair<std::string, int>>{{"0.52", 5}, {"1.2", 11}}) {
    const std::string png = (dir_ / "still.png").string();
    const CommandResult r = RunOmokage("still " + timeline + " --time " + time + " -o " + png);
    ASSERT_EQ(r.status, 0) << r.err;
    const cv::Mat still = ReadImageFile(png);
    ASSERT_EQ(still.cols, 128);
    ASSERT_TRUE(still.isContinuous());
    const double psnr = testing::Psnr(still.data, v.frames[frame].bgr.data(), still.total() * 3);
    EXPECT_GE(psnr, 35) << "still at " << time << " vs frame " << frame;
    // And it is that frame, not a neighbour.
    const int other = frame == 0 ? 11 : 0;
    EXPECT_LT(testing::Psnr(still.data, v.frames[other].bgr.data(), still.total() * 3), psnr);
  }
}

// A strip is the stills side by side, each labelled at its foot with its time.
TEST_F(RenderCliTest, StripIsTheStillsSideBySide) {
  const std::string timeline = Write("t.yaml", kSmall);
  const std::string strip_png = Path("strip.png");
  const CommandResult r =
      RunOmokage("still " + timeline + " --times 0.52,1.2 --tile 128 -o " + strip_png);
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat strip = ReadImageFile(strip_png);
  ASSERT_EQ(strip.cols, 256);
  ASSERT_EQ(strip.rows, 128);
  for (const auto& [time, left] :
       std::vector<std::pair<std::string, int>>{{"0.52", 0}, {"1.2", 128}}) {
    ASSERT_EQ(RunOmokage("still " + timeline + " --time " + time + " -o " + Path("one.png")).status,
              0);
    const cv::Mat one = ReadImageFile(Path("one.png"));
    const cv::Rect above_label(0, 0, 128, 100);
    EXPECT_EQ(cv::norm(strip(above_label + cv::Point(left, 0)), one(above_label), cv::NORM_INF), 0)
        << "the strip's frame at " << time;
    // The label is drawn below that.
    EXPECT_GT(
        cv::norm(strip(cv::Rect(left, 100, 128, 28)), one(cv::Rect(0, 100, 128, 28)), cv::NORM_INF),
        100);
  }
  const CommandResult small =
      RunOmokage("still " + timeline + " --times 0,0.6,1.2 -o " + Path("s.png"));
  ASSERT_EQ(small.status, 0) << small.err;
  EXPECT_EQ(ReadImageFile(Path("s.png")).size(), cv::Size(384, 128));  // the video's height
}

TEST_F(RenderCliTest, StripRefusesBadTimesAndSizes) {
  const std::string timeline = Write("t.yaml", kSmall);
  const std::string out = Path("strip.png");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--times 0,x", "--times wants up to 24 numbers"},
           {"--times 0,nan", "--times wants"},
           {"--times -1", "--times wants"},
           {"--times ''", "--times wants"},
           {"--times 0,5", "--times:"},  // past the end of the 1.2 s video
           {"--times 0 --time 0", "not both"},
           {"--times 0 --tile 5", "--tile wants"},
           {"--times 0 --tile 99999", "--tile wants"},
           {"--time 0 --tile 64", "--tile sets a strip's height"},
           {"--times 0 --background none", "a strip is opaque"},
       }) {
    const CommandResult r = RunOmokage("still " + timeline + " " + args + " -o " + out);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  std::string many = "0";
  for (int k = 1; k <= 24; ++k) many += ",0";
  EXPECT_EQ(RunOmokage("still " + timeline + " --times " + many + " -o " + out).status, 2);
}

TEST_F(RenderCliTest, FrameRangesStartAtZeroAndMatchTheWhole) {
  const std::string timeline = Write("t.yaml", kSmall);
  const std::string whole = (dir_ / "whole.mp4").string();
  const std::string part = (dir_ / "part.mp4").string();
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + whole + " --quiet --crf 10").status, 0);
  const CommandResult r =
      RunOmokage("render " + timeline + " -o " + part + " --frames 4:9 --crf 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("5/5 frames"), std::string::npos) << r.err;  // progress line
  const testing::ProbedVideo w = testing::ProbeVideo(whole);
  const testing::ProbedVideo p = testing::ProbeVideo(part);
  ASSERT_EQ(p.frames.size(), 5u);
  EXPECT_NEAR(p.duration, 0.5, 0.01);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(p.frames[k].time, k / 10.0, 1e-6);
    EXPECT_GT(
        testing::Psnr(p.frames[k].bgr.data(), w.frames[4 + k].bgr.data(), p.frames[k].bgr.size()),
        35)
        << k;
  }
}

// /dev/stdout is a link to the process's fd 1: into a pipe the finished file is copied
// (a rename cannot reach a pipe), onto a redirected file it is renamed as usual. Either
// way the link stays a link and the bytes are the whole faststart MP4.
TEST_F(RenderCliTest, StdoutTakesTheVideoThroughAPipeOrARedirect) {
  const std::string timeline = Write("t.yaml", kSmall);
  const std::string piped = Path("piped.mp4"), redirected = Path("redirected.mp4");
  const CommandResult through_pipe =
      RunOmokage("render " + timeline + " -o /dev/stdout --quiet | cat > " + piped);
  ASSERT_EQ(through_pipe.status, 0) << through_pipe.err;
  const CommandResult into_file =
      RunOmokage("render " + timeline + " -o /dev/stdout --quiet > " + redirected);
  ASSERT_EQ(into_file.status, 0) << into_file.err;
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
  for (const std::string& out : {piped, redirected}) {
    const testing::ProbedVideo v = testing::ProbeVideo(out);
    EXPECT_EQ(v.codec, "h264") << out;
    EXPECT_EQ(v.frames.size(), 12u) << out;
    const auto boxes = testing::TopLevelBoxes(out);
    const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
    EXPECT_LT(moov, std::find(boxes.begin(), boxes.end(), "mdat")) << out;
  }
  EXPECT_EQ(Files().size(), 2u);  // no temporary file left beside them
}

// An easing that turns the face away renders as asked, with a warning naming the frames
// (render) or the frame (still); --quiet keeps the progress out, not the warning.
TEST_F(RenderCliTest, FramesWhoseFaceLooksAwayAreAWarning) {
  const std::string timeline = Write("t.yaml",
                                     "format: omokage-timeline/1\nactor: builtin:synthetic\n"
                                     "video: {width: 64, height: 64, fps: 10}\nkeyframes:\n"
                                     "  - {time: 0, yaw: -30, ease: 'cubic-bezier(0.5, -10, 0.5, "
                                     "10)'}\n  - {time: 2, yaw: 30}\n");
  const CommandResult video =
      RunOmokage("render " + timeline + " -o " + Path("t.mp4") + " --quiet");
  ASSERT_EQ(video.status, 0) << video.err;
  EXPECT_EQ(video.err.rfind("omokage: warning: " + timeline + ": frames 2-8 (0.200-0.800 s)", 0),
            0u)
      << video.err;
  EXPECT_NE(video.err.find(": frames 12-18 (1.200-1.800 s)"), std::string::npos) << video.err;
  const CommandResult one = RunOmokage("still " + timeline + " --time 0.5 -o " + Path("t.png"));
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.err.find(": frame 5 (0.500 s) turns the head"), std::string::npos) << one.err;
  const CommandResult facing = RunOmokage("still " + timeline + " --time 1 -o " + Path("t.png"));
  ASSERT_EQ(facing.status, 0) << facing.err;
  EXPECT_EQ(facing.err, "");
}

TEST_F(RenderCliTest, BadInputsExitWith2AndOneLineAndWriteNothing) {
  const std::string head = "format: omokage-timeline/1\nactor: builtin:synthetic\n";
  const std::string kf = "keyframes:\n  - {time: 0}\n  - {time: 1}\n";
  struct Case {
    std::string yaml, args, words;
  };
  const std::vector<Case> cases = {
      {head + "video: {width: 127, height: 128}\n" + kf, "", "t.yaml:3:16: "},
      {head + "video: {fps: -5}\n" + kf, "", "t.yaml:3:14: "},
      {head + "durationn: 3\n" + kf, "", "did you mean 'duration'"},
      {head + "keyframes:\n  - {time: 2}\n  - {time: 1}\n", "", "t.yaml:5:12: "},
      {head + "keyframes:\n  - {time: 0, expression: {grumpy: 1}}\n", "", "smiling"},
      {head + "keyframes:\n  - {time: 0, ease: 'cubic-bezier(0, 0, 1)'}\n", "", "t.yaml:4:21: "},
      {head + "keyframes: [\n", "", "t.yaml:"},
      {"format: omokage-timeline/1\nactor: nobody/actor.yaml\n" + kf, "", "t.yaml:2:8: "},
      {head + kf, "--frames 5:2", "--frames"},
      {head + kf, "--crf 70", "--crf"},
      {head + kf, "--preset fastest", "--preset"},
      {head + kf, "--threds 2", "did you mean --threads"},
  };
  for (const Case& c : cases) {
    const std::string timeline = Write("t.yaml", c.yaml);
    const std::string out = (dir_ / "out.mp4").string();
    const CommandResult r = RunOmokage("render " + timeline + " -o " + out + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.yaml << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("omokage: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(Files().empty()) << c.yaml;
  }
  const CommandResult missing = RunOmokage("render " + (dir_ / "none.yaml").string());
  EXPECT_EQ(missing.status, 2) << missing.err;
  const std::string timeline = Write("t.yaml", head + kf);
  const CommandResult no_dir =
      RunOmokage("render " + timeline + " -o " + (dir_ / "no/such/x.mp4").string());
  EXPECT_EQ(no_dir.status, 2) << no_dir.err;
  const CommandResult late =
      RunOmokage("still " + timeline + " --time 5 -o " + (dir_ / "x.png").string());
  EXPECT_EQ(late.status, 2) << late.err;
  EXPECT_TRUE(Files().empty());
}

TEST_F(RenderCliTest, InterruptedRenderLeavesNoFile) {
  // Ctrl-C, kill, a closed terminal, a reader of stderr gone.
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    const std::string timeline = Write("long.yaml", R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 256, height: 256, fps: 30}
duration: 600
keyframes:
  - {time: 0, yaw: -30}
  - {time: 600, yaw: 30}
)");
    const std::string out = (dir_ / "long.mp4").string();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      execl(OMOKAGE_BINARY, OMOKAGE_BINARY, "render", timeline.c_str(), "-o", out.c_str(),
            "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until the render has started writing (its temporary file exists).
    bool started = false;
    for (int i = 0; i < 600 && !started; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      started = !Files().empty();
    }
    EXPECT_TRUE(started);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(pid, signal);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(Files().empty());
  }
}

}  // namespace
}  // namespace omokage
