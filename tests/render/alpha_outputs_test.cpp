// Outputs with alpha (.mov, .webm, PNG sequences) and `--background none` pictures, made
// from the built-in synthetic actor and read back: libav for the videos, OpenCV for the
// PNGs. Their alpha is compared with the engine's matte of the same frames.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thread>

#include "../video/alpha_probe.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render_cli.h"
#include "timeline/timeline.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

using AlphaOutputs = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

const char kClip[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 96, height: 96, fps: 10}
duration: 0.6
background: "#203040"
keyframes:
  - {time: 0, yaw: -20, expression: {neutral: 1}}
  - {time: 0.6, yaw: 20, pitch: 5, expression: {smiling: 1}}
)";

constexpr int kClipFrames = 6;

RenderJob JobFor(const Timeline& t, const std::string& output, int first, int end) {
  RenderJob job;
  job.output = output;
  job.kind = *OutputKindOfName(output);
  job.first_frame = first;
  job.end_frame = end;
  job.threads = 2;
  job.encoder.width = t.video.width;
  job.encoder.height = t.video.height;
  job.encoder.fps = t.video.fps;
  job.encoder.crf = t.video.crf;
  job.quiet = true;
  return job;
}

double MeanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / double(a.total() * a.channels());
}

// The pixels where the matte is fully opaque and where it is partly so.
struct MatteParts {
  cv::Mat opaque, seam;
};
MatteParts Parts(const cv::Mat& matte) { return {matte == 255, (matte > 0) & (matte < 255)}; }

TEST_F(AlphaOutputs, MovAndWebmCarryTheEnginesMatte) {
  const Timeline t = ParseTimeline(kClip, Path("t.yaml"));
  const FrameRenderer frames(t);
  for (const std::string name : {"clip.mov", "clip.webm"}) {
    ASSERT_EQ(RenderVideo(frames, JobFor(t, Path(name), 0, kClipFrames)), 0) << name;
    const testing::ProbedAlphaVideo v = testing::ProbeAlphaVideo(Path(name));
    const bool prores = name == "clip.mov";
    EXPECT_EQ(v.codec, prores ? "prores" : "vp9");
    // ProRes is written at 10 bits; FFmpeg's decoder gives 12.
    EXPECT_EQ(v.pixel_format, prores ? "yuva444p12le" : "yuva420p");
    ASSERT_EQ(v.frames.size(), size_t(kClipFrames)) << name;
    for (int i = 0; i < kClipFrames; ++i) {
      cv::Mat matte;
      const cv::Mat colour = frames.RenderMatted(i, 1, matte).clone();
      const cv::Mat& alpha = v.frames[i].alpha;
      ASSERT_EQ(alpha.size(), matte.size()) << name;
      const MatteParts parts = Parts(matte);
      ASSERT_GT(cv::countNonZero(parts.opaque), 500) << name << " frame " << i;
      ASSERT_GT(cv::countNonZero(parts.seam), 50) << name << " frame " << i;
      if (prores) {
        // 16-bit alpha samples of a 10-bit plane: every level comes back.
        EXPECT_EQ(cv::norm(alpha, matte, cv::NORM_INF), 0) << "frame " << i;
        EXPECT_LT(MeanAbsDiff(v.frames[i].bgr, colour), 1.5) << "frame " << i;
      } else {
        // Lossy: close on average, the person opaque and the background clear.
        EXPECT_LT(MeanAbsDiff(alpha, matte), 1.0) << "frame " << i;
        EXPECT_LE(cv::norm(alpha, matte, cv::NORM_INF), 32) << "frame " << i;
        EXPECT_GT(cv::mean(alpha, parts.opaque)[0], 250) << "frame " << i;
        EXPECT_LT(cv::mean(alpha, matte == 0)[0], 5) << "frame " << i;
        EXPECT_LT(MeanAbsDiff(v.frames[i].bgr, colour), 4.0) << "frame " << i;
      }
    }
  }
}

TEST_F(AlphaOutputs, APieceStartsAtZeroWithItsOwnFrames) {
  const Timeline t = ParseTimeline(kClip, Path("t.yaml"));
  const FrameRenderer frames(t);
  ASSERT_EQ(RenderVideo(frames, JobFor(t, Path("piece.mov"), 2, 5)), 0);
  const testing::ProbedAlphaVideo v = testing::ProbeAlphaVideo(Path("piece.mov"));
  ASSERT_EQ(v.frames.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(v.frames[k].time, k / 10.0, 1e-3);
    cv::Mat matte;
    frames.RenderMatted(2 + k, 1, matte);
    EXPECT_EQ(cv::norm(v.frames[k].alpha, matte, cv::NORM_INF), 0) << "frame " << 2 + k;
  }
}

TEST_F(AlphaOutputs, AnMp4OfBackgroundNoneShowsBlackAndSaysSo) {
  std::string clear = kClip;
  clear.replace(clear.find("\"#203040\""), 9, "none");
  const std::string timeline = Write("none.yaml", clear);
  const CommandResult r = RunOmokage("render " + timeline + " --quiet -o " + Path("none.mp4"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + timeline + ": an MP4 has no alpha"), std::string::npos)
      << r.err;
  const testing::ProbedVideo v = testing::ProbeVideo(Path("none.mp4"));
  ASSERT_EQ(v.frames.size(), size_t(kClipFrames));
  const std::uint8_t* corner = v.frames[0].bgr.data();
  for (int c = 0; c < 3; ++c) EXPECT_LE(corner[c], 3) << "channel " << c;
}

TEST_F(AlphaOutputs, APngSequenceIsTheMatteExactlyAndNumberedByTheTimelinesFrames) {
  const Timeline t = ParseTimeline(kClip, Path("t.yaml"));
  const FrameRenderer frames(t);
  // A piece of the clip into a new folder.
  ASSERT_EQ(RenderVideo(frames, JobFor(t, Path("frames/f%03d.png"), 2, 5)), 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(Path("frames"))) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"f002.png", "f003.png", "f004.png"}));
  for (int i = 2; i < 5; ++i) {
    const cv::Mat png = cv::imread(Path("frames/" + names[i - 2]), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(png.type(), CV_8UC4);
    cv::Mat matte;
    const cv::Mat colour = frames.RenderMatted(i, 1, matte).clone();
    cv::Mat planes[4];
    cv::split(png, planes);
    EXPECT_EQ(cv::norm(planes[3], matte, cv::NORM_INF), 0) << "frame " << i;
    // Where the person is opaque the colour is the frame's own, as the MP4 shows it.
    cv::Mat bgr;
    cv::merge(planes, 3, bgr);
    const cv::Mat composited = frames.Render(i, 1).clone();
    const cv::Mat opaque = matte == 255;
    ASSERT_GT(cv::countNonZero(opaque), 500);
    cv::Mat diff;
    cv::absdiff(bgr, composited, diff);
    diff.setTo(0, ~opaque);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "frame " << i;
  }
  // The rest into the same folder: the pieces fill it, the earlier files stay.
  ASSERT_EQ(RenderVideo(frames, JobFor(t, Path("frames/f%03d.png"), 0, 2)), 0);
  int count = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(Path("frames"))) ++count;
  EXPECT_EQ(count, 5);  // and no hidden temporary folder
}

TEST_F(AlphaOutputs, BackgroundNoneIsBlackWhereThePersonIsNot) {
  const Timeline t = ParseTimeline(kClip, Path("t.yaml"));
  Timeline none = t;
  none.background_none = true;
  const FrameRenderer coloured(t), clear(none);
  cv::Mat matte, clear_matte;
  const cv::Mat a = coloured.RenderMatted(3, 1, matte).clone();
  const cv::Mat b = clear.RenderMatted(3, 1, clear_matte).clone();
  EXPECT_EQ(cv::norm(matte, clear_matte, cv::NORM_INF), 0);  // the person's, whatever is behind
  // Where the person shows, the same colours; away from it, the background or black.
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  diff.setTo(0, matte == 0);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  cv::Mat away, is_colour, is_black;
  cv::erode(matte == 0, away, cv::Mat(), cv::Point(-1, -1), 3);
  ASSERT_GT(cv::countNonZero(away), 1000);
  cv::inRange(a, cv::Scalar(0x40, 0x30, 0x20), cv::Scalar(0x40, 0x30, 0x20), is_colour);
  cv::inRange(b, cv::Scalar(0, 0, 0), cv::Scalar(0, 0, 0), is_black);
  EXPECT_EQ(cv::countNonZero(away & ~is_colour), 0);
  EXPECT_EQ(cv::countNonZero(away & ~is_black), 0);
}

TEST_F(AlphaOutputs, StillWithBackgroundNoneIsAnRgbaPngOfTheMatte) {
  const std::string timeline = Write("t.yaml", kClip);
  CommandResult r =
      RunOmokage("still " + timeline + " --time 0.3 --background none -o " + Path("s.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat still = cv::imread(Path("s.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(still.type(), CV_8UC4);
  {
    const Timeline t = ParseTimeline(kClip, timeline);
    const FrameRenderer frames(t);
    cv::Mat matte;
    frames.RenderMatted(3, 1, matte);
    cv::Mat alpha;
    cv::extractChannel(still, alpha, 3);
    EXPECT_EQ(cv::norm(alpha, matte, cv::NORM_INF), 0);
  }
  // A timeline that says `background: none` gives the same picture.
  std::string clear = kClip;
  clear.replace(clear.find("\"#203040\""), 9, "none");
  const std::string none = Write("none.yaml", clear);
  r = RunOmokage("still " + none + " --time 0.3 -o " + Path("s2.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(cv::norm(cv::imread(Path("s2.png"), cv::IMREAD_UNCHANGED), still, cv::NORM_INF), 0);
  // JPEG has no alpha: refused, nothing written.
  for (const std::string& command :
       {"still " + timeline + " --time 0.3 --background none -o " + Path("s.jpg"),
        "still " + none + " --time 0.3 -o " + Path("s.jpg"),
        "still " + timeline + " --time 0.3 --background white -o " + Path("w.png")}) {
    r = RunOmokage(command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(Path("s.jpg")));
  EXPECT_FALSE(fs::exists(Path("w.png")));
}

TEST_F(AlphaOutputs, BadNamesAreRefusedAndNothingIsWritten) {
  const std::string timeline = Write("t.yaml", kClip);
  Write("file", "not a folder");
  struct Case {
    std::string output, words;
  };
  const std::vector<Case> cases = {
      {"out.avi", "cannot write this kind of output; give a name for .mp4"},
      {"frames/%d", "cannot write this kind of output"},
      {"out.png", "cannot write this kind of output"},
      {"out%05d.mp4", "cannot write this kind of output"},
      {"file/%05d.png", "is not a folder, so it cannot hold the frames"},
      {"no/such/%05d.png", "the folder " + Path("no") + " does not exist"},
  };
  for (const Case& c : cases) {
    const CommandResult r =
        RunOmokage("render " + timeline + " --quiet -o '" + Path(c.output) + "'");
    EXPECT_EQ(r.status, 2) << c.output << ": " << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << c.output << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::vector<std::string> files = Files();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, std::vector<std::string>{"file"});
}

TEST_F(AlphaOutputs, SpeechGoesIntoTheVideosAndIsNamedMissingFromPngs) {
  const std::string timeline =
      Write("talk.yaml", std::string(kClip) + "speech:\n  - {time: 0.1, text: \"Hi.\"}\n");
  for (const auto& [name, audio] : {std::pair{"talk.mov", "aac"}, std::pair{"talk.webm", "opus"}}) {
    const CommandResult r = RunOmokage("render " + timeline + " --quiet -o " + Path(name));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err, "") << name;
    const testing::ProbedAlphaVideo v = testing::ProbeAlphaVideo(Path(name));
    EXPECT_EQ(v.streams, testing::kVideoAndVoice) << name;
    EXPECT_EQ(v.audio_codec, audio) << name;
    EXPECT_FALSE(v.frames.empty());
    EXPECT_FALSE(v.frames.back().alpha.empty());
  }
  const CommandResult r = RunOmokage("render " + timeline + " --quiet -o " + Path("png/%04d.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + timeline + ": a PNG sequence has no sound"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(Path("png/0000.png")));
}

TEST_F(AlphaOutputs, AnInterruptedRenderLeavesNothing) {
  const std::string timeline = Write("long.yaml", R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 256, height: 256, fps: 30}
duration: 600
keyframes:
  - {time: 0, yaw: -30}
  - {time: 600, yaw: 30}
)");
  fs::create_directories(Path("old"));
  Write("old/keep.txt", "keep");
  for (const std::string out : {"long.mov", "long.webm", "new/%05d.png", "old/%05d.png"}) {
    const std::string path = Path(out);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      execl(OMOKAGE_BINARY, OMOKAGE_BINARY, "render", timeline.c_str(), "-o", path.c_str(),
            "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until the render has started writing (its temporary file or folder exists).
    const auto entries = [&] {
      int n = 0;
      for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir_)) ++n;
      return n;
    };
    const int before = entries();
    bool started = false;
    for (int i = 0; i < 600 && !started; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      started = entries() > before;
    }
    EXPECT_TRUE(started) << out;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << out;
    EXPECT_EQ(entries(), before) << out << ": something was left";
  }
  EXPECT_FALSE(fs::exists(Path("new")));
  EXPECT_TRUE(fs::exists(Path("old/keep.txt")));
}

}  // namespace
}  // namespace omokage
