// What the commands' outputs never do: overwrite one of the run's inputs, turn a device
// or pipe given as the destination into a regular file, replace a symbolic link, delete
// a folder of other files, or report success when the answer could not be written.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "../common/run_omokage.h"
#include "util/image_file.h"

namespace {

namespace fs = std::filesystem;

using omokage::testing::CommandResult;
using omokage::testing::RunShell;

using omokage::testing::ShellQuoted;

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

class OutputsCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("omokage_outputs_test_" + std::to_string(std::random_device{}())));
    fs::create_directories(*dir_);
    ASSERT_EQ(RunShell("OMOKAGE actor synth --size 128 --out " + ShellQuoted(Path("actor"))).status,
              0);
    std::ofstream(Path("t.yaml")) << "format: omokage-timeline/1\nactor: builtin:synthetic\n"
                                     "video: {width: 64, height: 64, fps: 10}\nduration: 0.3\n"
                                     "keyframes:\n  - {time: 0, yaw: 10}\n";
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static std::string Path(const std::string& name) { return (*dir_ / name).string(); }
  static std::string Actor() { return ShellQuoted(Path("actor/actor.yaml")); }
  static fs::path* dir_;
};
fs::path* OutputsCli::dir_ = nullptr;

TEST_F(OutputsCli, AnInputIsNeverTheOutput) {
  const std::string photo = Path("actor/neutral-0.png"), timeline = Path("t.yaml");
  const std::string photo_before = Bytes(photo), timeline_before = Bytes(timeline);
  fs::create_hard_link(timeline, Path("t-link.mp4"));
  const std::vector<std::string> commands = {
      "OMOKAGE frame " + Actor() + " --yaw 5 -o " + ShellQuoted(photo),
      "OMOKAGE render " + ShellQuoted(timeline) + " -o " + ShellQuoted(timeline),
      "OMOKAGE render " + ShellQuoted(timeline) + " -o " +
          ShellQuoted(Path("t-link.mp4")),  // same file
      // A copy of the photo, which `still` on the built-in actor does not read.
      "OMOKAGE still " + ShellQuoted(timeline) + " --time 0 -o " + ShellQuoted(Path("copy.png")),
  };
  fs::copy_file(photo, Path("copy.png"));
  for (size_t i = 0; i < 3; ++i) {
    const CommandResult r = RunShell(commands[i]);
    EXPECT_EQ(r.status, 2) << commands[i] << ": " << r.err;
    EXPECT_NE(r.err.find("one of the inputs"), std::string::npos) << r.err;
  }
  // One of the actor's photos, found out before any frame is drawn: the error is all
  // that `render` prints (no progress).
  std::ofstream(Path("t-actor.yaml")) << "format: omokage-timeline/1\nactor: actor/actor.yaml\n"
                                         "video: {width: 64, height: 64, fps: 10}\n"
                                         "duration: 60\nkeyframes:\n  - {time: 0, yaw: 10}\n";
  for (const std::string command : {"render", "still --time 1"}) {
    const CommandResult r =
        RunShell("OMOKAGE " + command + " " + ShellQuoted(Path("t-actor.yaml")) + " -o " +
                 ShellQuoted(photo));
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << command << ": " << r.err;
    // render refuses a .png by its name before it reads the actor.
    const bool refused = r.err.find("one of the inputs") != std::string::npos ||
                         (command == std::string("render") &&
                          r.err.find("cannot write this kind of output") != std::string::npos);
    EXPECT_TRUE(refused) << r.err;
  }
  EXPECT_EQ(Bytes(photo), photo_before);
  EXPECT_EQ(Bytes(timeline), timeline_before);
  // A file the command does not read may be replaced, as asked.
  EXPECT_EQ(RunShell(commands[3]).status, 0);
  EXPECT_NE(Bytes(Path("copy.png")), photo_before);
}

TEST_F(OutputsCli, ADeviceOrPipeStaysWhatItIs) {
  const std::string fifo = Path("pipe.png"), copy = Path("from-pipe.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // The reader takes what the pipe carries; the shell waits for it (a minute at most:
  // were the pipe never opened for writing, the reader would wait for ever).
  const CommandResult r = RunShell("timeout 60 cat " + ShellQuoted(fifo) + " >" +
                                   ShellQuoted(copy) + " & OMOKAGE frame " + Actor() +
                                   " --yaw 5 -o " + ShellQuoted(fifo) + "; s=$?; wait; exit $s");
  EXPECT_EQ(r.status, 0) << r.err;
  struct stat info;
  ASSERT_EQ(::stat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(omokage::ReadImageFile(copy).size(), cv::Size(128, 128));
  if (::geteuid() != 0) GTEST_SKIP() << "making a device node (a second /dev/null) needs root";
  const std::string null_device = Path("null.mp4");
  ASSERT_EQ(::mknod(null_device.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  EXPECT_EQ(RunShell("OMOKAGE render " + ShellQuoted(Path("t.yaml")) + " -o " +
                     ShellQuoted(null_device) + " --quiet")
                .status,
            0);
  ASSERT_EQ(::stat(null_device.c_str(), &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
}

// -o /dev/stdout: into a pipe the picture is a PNG; redirected to a file, the file's
// name says the type. A name that says none is refused before the work.
TEST_F(OutputsCli, StdoutTakesAPictureThroughAPipeOrARedirect) {
  const std::string piped = Path("piped"), redirected = Path("redirected.jpg");
  for (const std::string& command :
       {"OMOKAGE frame " + Actor() + " --yaw 5 -o /dev/stdout | cat > " + ShellQuoted(piped),
        "OMOKAGE still " + ShellQuoted(Path("t.yaml")) + " --time 0 -o /dev/stdout | cat > " +
            ShellQuoted(piped),
        "OMOKAGE actor synth --truth --yaw 5 --size 64 -o /dev/stdout | cat > " +
            ShellQuoted(piped)}) {
    fs::remove(piped);
    const CommandResult r = RunShell(command);
    EXPECT_EQ(r.status, 0) << command << ": " << r.err;
    EXPECT_EQ(Bytes(piped).substr(0, 8), "\x89PNG\r\n\x1a\n") << command;
    EXPECT_FALSE(omokage::ReadImageFile(piped).empty()) << command;
  }
  const CommandResult r =
      RunShell("OMOKAGE frame " + Actor() + " --yaw 5 -o /dev/stdout > " + ShellQuoted(redirected));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Bytes(redirected).substr(0, 2), "\xff\xd8") << "a JPEG";
  EXPECT_EQ(omokage::ReadImageFile(redirected).size(), cv::Size(128, 128));
  const CommandResult untyped = RunShell("OMOKAGE frame " + Actor() + " --yaw 5 -o /dev/stdout > " +
                                         ShellQuoted(Path("untyped")));
  EXPECT_EQ(untyped.status, 2);
  EXPECT_NE(untyped.err.find("no image type"), std::string::npos) << untyped.err;
  EXPECT_EQ(Bytes(Path("untyped")), "");
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST_F(OutputsCli, ALinkStaysALinkAndItsTargetIsWritten) {
  fs::create_symlink("linked.png", Path("link.png"));  // dangling until written
  EXPECT_EQ(
      RunShell("OMOKAGE frame " + Actor() + " --yaw 5 -o " + ShellQuoted(Path("link.png"))).status,
      0);
  EXPECT_TRUE(fs::is_symlink(Path("link.png")));
  EXPECT_EQ(omokage::ReadImageFile(Path("linked.png")).size(), cv::Size(128, 128));
}

TEST_F(OutputsCli, SynthReplacesOnlyAFolderOfAnEarlierActor) {
  const fs::path project = Path("project");
  fs::create_directories(project / "src");
  std::ofstream(project / "actor.yaml") << "hello\n";
  std::ofstream(project / "notes.txt") << "keep me\n";
  const CommandResult refused =
      RunShell("OMOKAGE actor synth --size 64 --out " + ShellQuoted(project.string()));
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_EQ(Bytes(project / "notes.txt"), "keep me\n");
  EXPECT_TRUE(fs::is_directory(project / "src"));
  EXPECT_EQ(Bytes(project / "actor.yaml"), "hello\n");
  // An earlier actor's folder, and nothing else, is replaced.
  ASSERT_EQ(RunShell("OMOKAGE actor synth --size 64 --out " + ShellQuoted(Path("again"))).status,
            0);
  const CommandResult replaced =
      RunShell("OMOKAGE actor synth --size 96 --out " + ShellQuoted(Path("again")));
  EXPECT_EQ(replaced.status, 0) << replaced.err;
  EXPECT_EQ(omokage::ReadImageFile(Path("again/neutral-0.png")).size(), cv::Size(96, 96));
}

TEST_F(OutputsCli, NoActorIsWrittenThatCheckWouldRefuse) {
  for (const std::string views : {"neutral:-30:5", "neutral:-30:5,neutral:-30:5"}) {
    const std::string out = Path("refused");
    const CommandResult r =
        RunShell("OMOKAGE actor synth --size 32 --views " + views + " --out " + out);
    EXPECT_EQ(r.status, 2) << views << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << views;
  }
}

TEST_F(OutputsCli, AnAnswerThatCannotBeWrittenIsAFailure) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  for (const std::string& command : {"OMOKAGE points " + Actor() + " --yaw 5",
                                     "OMOKAGE check " + Actor(), std::string("OMOKAGE --help")}) {
    const CommandResult r = RunShell(command + " >/dev/full");
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write to standard output"), std::string::npos) << r.err;
  }
}

TEST_F(OutputsCli, NoOutputAppearsWhenAnotherCannot) {
  const CommandResult r =
      RunShell("OMOKAGE actor synth --truth --yaw 5 --size 64 -o " + ShellQuoted(Path("t9.png")) +
               " --mask " + ShellQuoted(Path("no-such-folder/m.png")));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(Path("t9.png")));
}

TEST_F(OutputsCli, WeightsTooLargeToAddUpAreRefused) {
  const CommandResult r =
      RunShell("OMOKAGE points " + Actor() + " --yaw 5 --expression neutral=1e308,smiling=1e308");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("from -10 to 10"), std::string::npos) << r.err;
}

}  // namespace
