#include "actor/pts_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "exact_actor.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::TempDir;

// The InputError ParsePts throws for `text`, or a failed test.
InputError PtsError(const std::string& text, bool allow_nan = false) {
  try {
    ParsePts(text, "sample.pts", allow_nan);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

TEST(PtsFile, ParsesTheIbugFormat) {
  const Eigen::MatrixX2d points = ParsePts(
      "version: 1\nn_points:  3\n{\n101.5 220.25\n-3 4e2\n  0.125\t7 \n}\n", "a.pts", false);
  ASSERT_EQ(points.rows(), 3);
  EXPECT_EQ(points(0, 0), 101.5);
  EXPECT_EQ(points(0, 1), 220.25);
  EXPECT_EQ(points(1, 0), -3);
  EXPECT_EQ(points(1, 1), 400);
  EXPECT_EQ(points(2, 0), 0.125);
  EXPECT_EQ(points(2, 1), 7);
}

TEST(PtsFile, AcceptsWindowsLineEndsAndTightColons) {
  const Eigen::MatrixX2d points =
      ParsePts("version:1\r\nn_points:2\r\n{\r\n1 2\r\n3 4\r\n}\r\n", "a.pts", false);
  ASSERT_EQ(points.rows(), 2);
  EXPECT_EQ(points(1, 1), 4);
}

TEST(PtsFile, HiddenPointsOnlyWhenAllowed) {
  const std::string text = "version: 1\nn_points: 2\n{\nnan nan\n3 4\n}\n";
  const Eigen::MatrixX2d points = ParsePts(text, "s.pts", true);
  EXPECT_TRUE(std::isnan(points(0, 0)) && std::isnan(points(0, 1)));
  EXPECT_EQ(points(1, 0), 3);
  const InputError e = PtsError(text);
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos) << e.what();
}

TEST(PtsFile, HalfHiddenPointIsAnError) {
  const InputError e = PtsError("version: 1\nn_points: 1\n{\nnan 4\n}\n", true);
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_NE(std::string(e.what()).find("both"), std::string::npos) << e.what();
}

struct BadPts {
  const char* text;
  int line;
  int column;
  const char* says;
};

TEST(PtsFile, ErrorsNameTheLineAndTheProblem) {
  const BadPts cases[] = {
      {"version: 2\nn_points: 1\n{\n1 2\n}\n", 1, 10, "unknown .pts version '2'"},
      {"n_points: 1\n{\n1 2\n}\n", 2, 1, "missing 'version:'"},
      {"version: 1\n{\n1 2\n}\n", 2, 1, "missing 'n_points:'"},
      {"version: 1\nn_points: many\n{\n1 2\n}\n", 2, 11, "n_points must be a whole number"},
      {"version: 1\nn_points: 0\n{\n}\n", 2, 11, "n_points must be a whole number"},
      {"version: 1\nn_points: 3\n{\n1 2\n3 4\n}\n", 6, 1, "n_points says 3 but the file lists 2"},
      {"version: 1\nn_points: 1\n{\n1 2\n3 4\n}\n", 5, 1, "more points than n_points (1)"},
      {"version: 1\nn_points: 1\n{\n1 abc\n}\n", 4, 3, "'abc' is not a number"},
      {"version: 1\nn_points: 1\n{\n1 2 3\n}\n", 4, 5, "exactly two numbers"},
      {"version: 1\nn_points: 1\n{\n1\n}\n", 4, 1, "exactly two numbers"},
      {"version: 1\nn_points: 1\n{\n1 inf\n}\n", 4, 3, "not finite"},
      {"version: 1\nn_points: 1\n{\n1 2\n", 5, 1, "missing '}'"},
      {"version: 1\nn_points: 1\n1 2\n}\n", 3, 1, "expected 'version: 1', 'n_points: N' or '{'"},
      {"version: 1\nn_points: 1\n", 3, 1, "missing '{'"},
      {"version: 1\nn_points: 1\n{\n1 2\n}\nextra\n", 6, 1, "after the closing '}'"},
      {"", 1, 1, "missing '{'"},
      {"0 1 2\n3 4 5\n", 1, 1, "is this an iBUG .pts file?"},
      {"version: 1 extra\nn_points: 1\n{\n1 2\n}\n", 1, 12, "write the header line as"},
  };
  for (const BadPts& c : cases) {
    const InputError e = PtsError(c.text);
    EXPECT_EQ(e.loc().file, "sample.pts");
    EXPECT_EQ(e.loc().line, c.line) << c.text << " -> " << e.what();
    EXPECT_EQ(e.loc().column, c.column) << c.text << " -> " << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(PtsFile, MissingFileNamesThePath) {
  TempDir dir("pts");
  const std::string path = dir.File("absent.pts");
  try {
    LoadPts(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, path);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

TEST(PtsFile, SaveThenLoadIsExactForRandomPoints) {
  TempDir dir("pts");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-1e4, 1e4);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixX2d points(1 + trial * 7, 2);
    for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = value(rng) / (trial + 1);
    if (trial % 3 == 0) points.row(0).setConstant(std::numeric_limits<double>::quiet_NaN());
    const std::string path = dir.File("p" + std::to_string(trial) + ".pts");
    SavePts(path, points);
    const Eigen::MatrixX2d back = LoadPts(path, /*allow_nan=*/true);
    ASSERT_EQ(back.rows(), points.rows());
    for (Eigen::Index i = 0; i < points.size(); ++i) {
      if (std::isnan(points.data()[i])) {
        EXPECT_TRUE(std::isnan(back.data()[i]));
      } else {
        EXPECT_EQ(back.data()[i], points.data()[i]);
      }
    }
  }
  // Nothing but the saved files: the temporaries were renamed away.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 20);
}

TEST(PtsFile, SaveReplacesAnExistingFileWhole) {
  TempDir dir("pts");
  const std::string path = dir.File("p.pts");
  SavePts(path, Eigen::MatrixX2d::Constant(50, 2, 1.5));
  SavePts(path, Eigen::MatrixX2d::Constant(2, 2, 2.5));
  const Eigen::MatrixX2d back = LoadPts(path);
  ASSERT_EQ(back.rows(), 2);
  EXPECT_EQ(back(1, 1), 2.5);
}

}  // namespace
}  // namespace omokage
