// `omokage actor synth` run for real: deterministic output, exit status 2 and a one-line
// message on bad input, nothing written then.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "../common/run_omokage.h"
#include "synthetic/head_model.h"

namespace fs = std::filesystem;

namespace {

using omokage::testing::CommandResult;
using omokage::testing::RunOmokage;

class ActorSynthCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("omokage-synth-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(ActorSynthCli, SameCommandWritesIdenticalFiles) {
  const std::string views =
      " --size 96 --views neutral:-30:5,neutral:30:-5,smiling:-25:0,smiling:20:4";
  ASSERT_EQ(RunOmokage("actor synth --out " + Path("a") + views).status, 0);
  ASSERT_EQ(RunOmokage("actor synth --out " + Path("b") + views).status, 0);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "a")) {
    const fs::path other = dir_ / "b" / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(Read(entry.path()), Read(other)) << entry.path().filename();
    ++files;
  }
  EXPECT_EQ(files, 1 + 1 + 4 * 2);  // manifest, mesh, 4 photos with their points
  const std::string manifest = Read(dir_ / "a" / "actor.yaml");
  EXPECT_NE(manifest.find("reference"), std::string::npos);
  EXPECT_LT(manifest.find("neutral"), manifest.find("smiling"));
  // Writing again over an earlier actor replaces it.
  EXPECT_EQ(RunOmokage("actor synth --out " + Path("a") + views).status, 0);

  const std::string truth =
      " --truth --yaw 12.5 --pitch -8 --roll 3 --expression smiling=0.4,mouth_o=0.6 --size 128";
  ASSERT_EQ(RunOmokage("actor synth" + truth + " -o " + Path("t1.png") + " --points " +
                       Path("t1.pts") + " --mask " + Path("m1.png"))
                .status,
            0);
  ASSERT_EQ(RunOmokage("actor synth" + truth + " -o " + Path("t2.png") + " --points " +
                       Path("t2.pts") + " --mask " + Path("m2.png"))
                .status,
            0);
  EXPECT_EQ(Read(Path("t1.png")), Read(Path("t2.png")));
  EXPECT_EQ(Read(Path("t1.pts")), Read(Path("t2.pts")));
  EXPECT_EQ(Read(Path("m1.png")), Read(Path("m2.png")));
  const std::string count = std::to_string(omokage::synthetic::Head().features.size());
  EXPECT_NE(Read(Path("t1.pts")).find("n_points: " + count), std::string::npos);
}

TEST_F(ActorSynthCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string out = " -o " + Path("x.png") + " --points " + Path("x.pts");
  const std::string cases[] = {
      "actor synth",
      "actor synth --truth --yaw 10",  // no -o
      "actor synth --truth --yaw ten" + out,
      "actor synth --truth --expression grin=1" + out,
      "actor synth --truth --expression neutral=1,smiling=-1" + out,
      "actor synth --truth --size 4" + out,
      "actor synth --truth --sample " + Path("s.pts") + out,
      "actor synth --truth --yaw 5 -o " + Path("x.jpg"),
      "actor synth --truth --yow 5" + out,
      "actor synth --out " + Path("d") + " --views neutral:-30",
      "actor synth --out " + Path("d") + " --views smirk:-30:5,smirk:30:5",
      "actor synth --out " + Path("d") + " --size 100000",
      "actor synth --out " + Path("d") + " --yaw 10",
      "actor synth stray --out " + Path("d"),
  };
  for (const std::string& c : cases) {
    const CommandResult run = RunOmokage(c);
    const std::string& err = run.err;
    EXPECT_EQ(run.status, 2) << c;
    EXPECT_EQ(err.rfind("omokage: error: ", 0), 0u) << c << "\n" << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << c << "\n" << err;
    EXPECT_FALSE(fs::exists(Path("x.png")) || fs::exists(Path("x.pts")) || fs::exists(Path("d")))
        << c;
  }
  // A folder holding something else is not overwritten.
  fs::create_directories(dir_ / "busy");
  std::ofstream(dir_ / "busy" / "notes.txt") << "mine";
  EXPECT_EQ(RunOmokage("actor synth --out " + Path("busy") + " --size 64").status, 2);
  EXPECT_EQ(Read(dir_ / "busy" / "notes.txt"), "mine");
}

TEST_F(ActorSynthCli, HelpExitsZero) { EXPECT_EQ(RunOmokage("actor synth --help").status, 0); }

}  // namespace
