// Hostile inputs through the real binary: each is one located line and exit 2, quickly,
// never a crash, a hang or the memory filled.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::ExpectOneLineError;
using testing::RunOmokageArgs;
using testing::TempDir;
using testing::WriteText;

const char kTimelineHead[] = "format: omokage-timeline/1\nactor: builtin:synthetic\n";

std::string BillionLaughs() {
  std::string yaml = "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int level = 1; level <= 10; ++level) {
    yaml += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) yaml += (i ? ", *l" : "*l") + std::to_string(level - 1);
    yaml += "]\n";
  }
  return yaml;
}

TEST(CliHostileInput, SelfReferencingAliasesAreRefused) {
  TempDir dir("cli-hostile");
  WriteText(dir / "t.yaml", std::string(kTimelineHead) + "x: &a [*a]\nkeyframes: [{time: 0}]\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir / "t.yaml"}), "t.yaml:3:");
  ExpectOneLineError(RunOmokageArgs({"render", dir / "t.yaml", "-o", dir / "t.mp4"}), "t.yaml:3:");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  WriteText(actor.manifest(), actor.ManifestText() + "x: &a {y: *a}\n");
  ExpectOneLineError(RunOmokageArgs({"check", actor.manifest()}), "contains it");
}

TEST(CliHostileInput, AliasBombsAreRefused) {
  TempDir dir("cli-hostile");
  WriteText(dir / "t.yaml",
            std::string(kTimelineHead) + BillionLaughs() + "keyframes: [{time: 0}]\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir / "t.yaml"}), "more than 1000000 values");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  WriteText(actor.manifest(), actor.ManifestText() + BillionLaughs());
  ExpectOneLineError(RunOmokageArgs({"check", actor.manifest()}), "more than 1000000 values");
}

TEST(CliHostileInput, DevicesAndLinkLoopsAreNamedForWhatTheyAre) {
  TempDir dir("cli-hostile");
  ExpectOneLineError(RunOmokageArgs({"check", "/dev/zero"}), "/dev/zero: is a device");
  ExpectOneLineError(RunOmokageArgs({"render", "/dev/zero", "-o", dir / "x.mp4"}),
                     "/dev/zero: is a device");
  std::filesystem::create_symlink("b.yaml", dir / "a.yaml");
  std::filesystem::create_symlink("a.yaml", dir / "b.yaml");
  ExpectOneLineError(RunOmokageArgs({"check", dir / "a.yaml"}), "loop of symbolic links");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  ExpectOneLineError(RunOmokageArgs({"points", actor.manifest(), "--sample", "/dev/zero"}),
                     "/dev/zero: is a device");
}

TEST(CliHostileInput, RawBytesOfTheInputAreEscapedInMessages) {
  TempDir dir("cli-hostile");
  WriteText(dir / "t.yaml",
            std::string(kTimelineHead) + "\"k\\e]0;owned\\a\": 1\nkeyframes: [{time: 0}]\n");
  const auto run = RunOmokageArgs({"check", dir / "t.yaml"});
  ExpectOneLineError(run, "unknown key 'k\\x1B]0;owned\\x07'");
  EXPECT_EQ(run.err.find('\x1B'), std::string::npos);
  EXPECT_EQ(run.err.find('\x07'), std::string::npos);
}

TEST(CliHostileInput, AnglesBeyondAFullTurnAreRefused) {
  TempDir dir("cli-hostile");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  for (const std::string option : {"--yaw", "--pitch", "--roll"}) {
    ExpectOneLineError(RunOmokageArgs({"points", actor.manifest(), option, "1e308"}),
                       option + " is 1e308; give an angle from -360 to 360 degrees");
  }
  EXPECT_EQ(RunOmokageArgs({"points", actor.manifest(), "--yaw", "-360"}).status, 0);
}

}  // namespace
}  // namespace omokage
