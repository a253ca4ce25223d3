#include "app/cli_args.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace omokage {
namespace {

TEST(CliArgs, ValuesFlagsAndPositionals) {
  const ParsedArgs p =
      ParseArgs("render", {"t.yaml", "-o", "out.mp4", "--frames=0:10", "--quiet", "x"},
                {"output", "frames"}, {"quiet"});
  EXPECT_EQ(p.positional, (std::vector<std::string>{"t.yaml", "x"}));
  EXPECT_EQ(p.Get("output"), "out.mp4");
  EXPECT_EQ(p.Get("frames"), "0:10");
  EXPECT_TRUE(p.Has("quiet"));
  EXPECT_FALSE(p.Has("verbose"));
  EXPECT_EQ(p.Get("quiet"), std::nullopt);
}

TEST(CliArgs, UnknownOptionSuggestsTheClosest) {
  try {
    ParseArgs("render", {"--fraems", "1:2"}, {"output", "frames"}, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean --frames?"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseArgs("render", {"--quiet=1"}, {}, {"quiet"}), InputError);
  EXPECT_THROW(ParseArgs("render", {"--output"}, {"output"}, {}), InputError);
}

TEST(CliArgs, Numbers) {
  const ParsedArgs p = ParseArgs("x", {"--a", "2.5", "--b", "7", "--c", "7.5", "--d", "1e999"},
                                 {"a", "b", "c", "d"}, {});
  EXPECT_EQ(p.GetDouble("a"), 2.5);
  EXPECT_EQ(p.GetInt("b"), 7);
  EXPECT_EQ(p.GetDouble("missing"), std::nullopt);
  EXPECT_THROW(p.GetInt("c"), InputError);
  EXPECT_THROW(p.GetDouble("d"), InputError);
}

TEST(CliArgs, Sizes) {
  EXPECT_EQ(ParseSize("size", "640x480"), std::make_pair(640, 480));
  EXPECT_EQ(ParseSize("size", "1X2"), std::make_pair(1, 2));
  EXPECT_EQ(ParseSize("size", "384"), std::make_pair(384, 384));
  for (const char* bad :
       {"0", "16385", "+384", "384 ", "0x10", "10x0", "16385x2", "axb", "10x10x", "-5x5", ""}) {
    EXPECT_THROW(ParseSize("size", bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace omokage
