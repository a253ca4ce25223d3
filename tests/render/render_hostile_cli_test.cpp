// `render`, `check` and `still` against hostile timelines and signals: they agree on
// what they refuse, outputs go only where and as what they may, temporary files cannot be
// hijacked and do not outlive their process, and the same timeline gives the same bytes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "render_cli.h"

namespace omokage {
namespace {

using testing::Bytes;
namespace fs = std::filesystem;

using RenderHostileTest = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

const char kHead[] = "format: omokage-timeline/1\nactor: builtin:synthetic\n";
const char kTiny[] =
    "video: {width: 64, height: 64, fps: 10}\nduration: 0.5\n"
    "keyframes:\n  - {time: 0, yaw: -20}\n  - {time: 0.5, yaw: 20}\n";

int OneLineCount(const std::string& err) { return int(std::count(err.begin(), err.end(), '\n')); }

TEST_F(RenderHostileTest, TheSameTimelineGivesTheSameBytes) {
  const std::string timeline =
      Write("t.yaml", std::string(kHead) + kTiny + "speech:\n  - {time: 0.1, text: \"Hi.\"}\n");
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("a.mp4") + " --quiet").status, 0);
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("b.mp4") + " --quiet").status, 0);
  const std::string a = Bytes(Path("a.mp4")), b = Bytes(Path("b.mp4"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the two renders differ (" << a.size() << " and " << b.size() << " bytes)";
}

TEST_F(RenderHostileTest, CheckAndRenderRefuseTheSameTimelines) {
  const std::string kf = "keyframes:\n  - {time: 0}\n  - {time: 0.3}\n";
  struct Case {
    std::string yaml, words;
  };
  const std::vector<Case> cases = {
      {"actor: builtin:synthetic\n" + kf, "t.yaml:1:1: missing the 'format:' key"},
      {std::string(kHead) + "output: ../x.mp4\n" + kf, "t.yaml:3:9: output '../x.mp4' is outside"},
      {std::string(kHead) + "output: out.png\n" + kf,
       "t.yaml:3:9: output 'out.png' is not a kind of output render writes"},
      {std::string(kHead) + "video: {width: 8192, height: 8192}\n" + kf,
       "t.yaml:3:8: video 8192x8192"},
      {std::string(kHead) + "keyframes:\n  - {time: 0, yaw: -30, ease: 'cubic-bezier(0.3, 1e308, "
                            "0.7, -1e308)'}\n  - {time: 0.3, yaw: 30}\n",
       "t.yaml:4:31: cubic-bezier"},
  };
  for (const Case& c : cases) {
    const std::string timeline = Write("t.yaml", c.yaml);
    for (const std::string& command : {"check " + timeline, "render " + timeline + " --quiet",
                                       "still " + timeline + " --time 0 -o " + Path("s.png")}) {
      const CommandResult r = RunOmokage(command);
      EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
      EXPECT_NE(r.err.find(c.words), std::string::npos) << command << "\n" << r.err;
      EXPECT_EQ(OneLineCount(r.err), 1) << r.err;
    }
    EXPECT_TRUE(Files().empty()) << c.yaml;
  }
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "x.mp4"));
}

TEST_F(RenderHostileTest, AnOvershootingEasingIsRenderedWhereCheckSaysOk) {
  // Far beyond its keyframes, but finite: check, render and still all accept it and warn
  // of the same turned-away frames.
  const std::string timeline =
      Write("t.yaml", std::string(kHead) +
                          "video: {width: 64, height: 64, fps: 10}\nkeyframes:\n"
                          "  - {time: 0, yaw: -30, ease: 'cubic-bezier(0.3, 10, 0.7, -10)'}\n  - "
                          "{time: 1, yaw: 30}\n");
  const CommandResult check = RunOmokage("check " + timeline);
  const CommandResult render =
      RunOmokage("render " + timeline + " -o " + Path("t.mp4") + " --quiet");
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_NE(check.err.find("warning"), std::string::npos) << check.err;
  EXPECT_EQ(check.err, render.err);
}

TEST_F(RenderHostileTest, OutputsMustBeAKindRenderWritesByName) {
  const std::string timeline = Write("t.yaml", std::string(kHead) + kTiny);
  // A picture alone, a frame number in a name that is not a PNG's, other videos.
  for (const char* out : {"out.png", "out", "out.avi", "f%05d.jpg", "out%d.mp4", "f%d/%d.png"}) {
    const CommandResult r = RunOmokage("render " + timeline + " -o '" + Path(out) + "'");
    EXPECT_EQ(r.status, 2) << out << ": " << r.err;
    EXPECT_NE(r.err.find("render cannot write this kind of output; give a name for .mp4 "
                         "(H.264), .mov (ProRes 4444 with alpha), .webm (VP9 with alpha), or a "
                         "numbered PNG name such as frames/%05d.png (RGBA)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(OneLineCount(r.err), 1) << r.err;
  }
  EXPECT_TRUE(Files().empty());
  // A device takes MP4 bytes whatever its name.
  EXPECT_EQ(RunOmokage("render " + timeline + " -o /dev/null --quiet").status, 0);
}

TEST_F(RenderHostileTest, ARenderTooLargeForTheMemoryIsRefusedUpFront) {
  // 8192x4352 with 256 synthesis threads holds 512 frames of 107 MB in flight alone.
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (memory > 50e9) GTEST_SKIP() << "this machine has the memory for it";
  const std::string timeline =
      Write("big.yaml",
            std::string(kHead) + "video: {width: 8192, height: 4352}\nkeyframes:\n  - {time: 0}\n");
  const CommandResult r =
      RunOmokage("render " + timeline + " -o " + Path("big.mp4") + " --threads 256");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("big.yaml: a 8192x4352 video with 256 synthesis threads needs about"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(OneLineCount(r.err), 1) << r.err;
  EXPECT_TRUE(Files().empty());
}

// Starts `omokage ARGS` in a child that waits for `go` before it runs, so its pid is known
// beforehand.
pid_t StartPaused(const std::vector<std::string>& args, int& go) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[1]);
    char byte;
    if (read(fds[0], &byte, 1) != 1) _exit(126);
    std::vector<char*> argv = {const_cast<char*>(OMOKAGE_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(OMOKAGE_BINARY, argv.data());
    _exit(127);
  }
  close(fds[0]);
  go = fds[1];
  return pid;
}

int WaitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST_F(RenderHostileTest, ALinkPlantedAtTheTemporaryNameIsNotFollowed) {
  const std::string timeline = Write("t.yaml", std::string(kHead) + kTiny);
  const std::string victim = Write("victim.txt", "keep me");
  int go = -1;
  const pid_t pid = StartPaused({"render", timeline, "-o", Path("out.mp4"), "--quiet"}, go);
  ASSERT_GT(pid, 0);
  // The name earlier versions wrote to, predictable from the pid.
  fs::create_symlink(victim, dir_ / (".out.partial-" + std::to_string(pid) + ".mp4"));
  ASSERT_EQ(write(go, "x", 1), 1);
  close(go);
  const int status = WaitFor(pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(victim);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "keep me");
  EXPECT_GT(fs::file_size(Path("out.mp4")), 1000u);
}

TEST_F(RenderHostileTest, PartialsOfDeadProcessesAreRemovedByTheNextRender) {
  const std::string timeline = Write("t.yaml", std::string(kHead) + kTiny);
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  WaitFor(dead);
  const std::string d = std::to_string(dead);
  Write(".out.partial-" + d + ".mp4", "left by SIGKILL");
  Write(".out.partial-" + d + "-00c0ffee.mp4", "left by SIGKILL");
  Write(".other.partial-" + d + ".mp4", "another output's");
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("out.mp4") + " --quiet").status, 0);
  std::vector<std::string> files = Files();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".other.partial-" + d + ".mp4", "out.mp4"}));
}

const char kLong[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 256, height: 256, fps: 30}
duration: 600
keyframes:
  - {time: 0, yaw: -30}
  - {time: 600, yaw: 30}
)";

// Starts a long render and waits until it writes (its temporary file exists).
pid_t StartLongRender(const std::string& timeline, const std::string& out,
                      const std::function<bool()>& writing) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl(OMOKAGE_BINARY, OMOKAGE_BINARY, "render", timeline.c_str(), "-o", out.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 600 && !writing(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return pid;
}

TEST_F(RenderHostileTest, EveryCatchableEndingSignalLeavesNoFile) {
  const std::string timeline = Write("long.yaml", kLong);
  const std::string out = Path("long.mp4");
  for (int signal : {SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGXCPU}) {
    const pid_t pid = StartLongRender(timeline, out, [this] { return !Files().empty(); });
    EXPECT_FALSE(Files().empty()) << signal;
    kill(pid, signal);
    const int status = WaitFor(pid);
    ASSERT_TRUE(WIFEXITED(status)) << signal;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    EXPECT_TRUE(Files().empty()) << signal;
  }
  // abort() does not come back: the file goes, and the program ends by the signal.
  const pid_t pid = StartLongRender(timeline, out, [this] { return !Files().empty(); });
  EXPECT_FALSE(Files().empty());
  kill(pid, SIGABRT);
  const int status = WaitFor(pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT) << status;
  EXPECT_TRUE(Files().empty());
}

TEST_F(RenderHostileTest, CtrlCWhileSpeechIsSpokenEndsTheRenderThen) {
  // Five lines of about ten minutes each: espeak-ng takes seconds to speak them.
  std::string text;
  while (text.size() + 41 < 10000) text += "Hello there, this is a long speech line. ";
  std::string yaml =
      std::string(kHead) +
      "video: {width: 64, height: 64, fps: 10}\nkeyframes:\n  - {time: 0}\nspeech:\n";
  for (int i = 0; i < 5; ++i) {
    yaml += "  - {time: " + std::to_string(i * 1000) + ", text: \"" + text + "\"}\n";
  }
  const std::string timeline = Write("talk.yaml", yaml);
  const pid_t pid = fork();
  if (pid == 0) {
    execl(OMOKAGE_BINARY, OMOKAGE_BINARY, "render", timeline.c_str(), "-o",
          Path("talk.mp4").c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGINT);
  const int status = WaitFor(pid);
  // Ended by the signal while speaking, not after the speech with status 130.
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_TRUE(Files().empty()) << Files().front();
}

}  // namespace
}  // namespace omokage
