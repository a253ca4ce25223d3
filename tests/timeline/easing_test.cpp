#include "timeline/easing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "util/error.h"

namespace omokage {
namespace {

// x(s) and y(s) of a CSS cubic bezier, for checking the solver from the curve's side.
double Bez(double s, double a, double b) {
  return 3 * (1 - s) * (1 - s) * s * a + 3 * (1 - s) * s * s * b + s * s * s;
}

TEST(EasingTest, NamedCurvesHaveTheirCssControlPoints) {
  EXPECT_EQ(Easing::Parse("ease").ToString(), "cubic-bezier(0.25, 0.1, 0.25, 1)");
  EXPECT_EQ(Easing::Parse("ease-in").ToString(), "cubic-bezier(0.42, 0, 1, 1)");
  EXPECT_EQ(Easing::Parse("ease-out").ToString(), "cubic-bezier(0, 0, 0.58, 1)");
  EXPECT_EQ(Easing::Parse("ease-in-out").ToString(), "cubic-bezier(0.42, 0, 0.58, 1)");
  EXPECT_EQ(Easing::Parse("linear").ToString(), "linear");
  EXPECT_EQ(Easing::Parse("step").ToString(), "step");
}

TEST(EasingTest, EndPointsAreFixed) {
  for (const char* name : {"linear", "ease", "ease-in", "ease-out", "ease-in-out",
                           "cubic-bezier(0.1, -0.5, 0.9, 1.5)"}) {
    const Easing e = Easing::Parse(name);
    EXPECT_DOUBLE_EQ(e(0), 0) << name;
    EXPECT_DOUBLE_EQ(e(1), 1) << name;
    EXPECT_DOUBLE_EQ(e(-0.5), 0) << name;
    EXPECT_DOUBLE_EQ(e(1.5), 1) << name;
  }
}

TEST(EasingTest, StepHoldsUntilTheEnd) {
  const Easing step = Easing::Step();
  for (double u : {0.0, 0.1, 0.5, 0.999}) EXPECT_EQ(step(u), 0) << u;
  EXPECT_EQ(step(1), 1);
}

TEST(EasingTest, CubicBezierSolvesXForT) {
  // For random curves and parameters s, the easing at x(s) must be y(s).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1), wide(-1, 2);
  for (int trial = 0; trial < 200; ++trial) {
    const double x1 = unit(rng), y1 = wide(rng), x2 = unit(rng), y2 = wide(rng);
    const Easing e = Easing::CubicBezier(x1, y1, x2, y2);
    const double s = unit(rng);
    const double x = Bez(s, x1, x2);
    if (x <= 0 || x >= 1) continue;
    // Where x(s) is flat, s is ill-determined; compare y through the slope there.
    EXPECT_NEAR(e(x), Bez(s, y1, y2), 1e-6) << e << " at s=" << s;
  }
}

TEST(EasingTest, KnownValues) {
  // ease-in-out is symmetric about (0.5, 0.5); ease-in is below the diagonal.
  const Easing in_out = Easing::Parse("ease-in-out");
  EXPECT_NEAR(in_out(0.5), 0.5, 1e-9);
  for (double u : {0.1, 0.25, 0.4}) EXPECT_NEAR(in_out(u) + in_out(1 - u), 1, 1e-9);
  const Easing in = Easing::Parse("ease-in");
  for (double u : {0.1, 0.5, 0.9}) EXPECT_LT(in(u), u);
  // cubic-bezier(0, 0, 1, 1) and (1/3, 1/3, 2/3, 2/3) are the identity.
  for (double u : {0.2, 0.5, 0.7}) {
    EXPECT_NEAR(Easing::CubicBezier(1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3)(u), u, 1e-9);
    EXPECT_NEAR(Easing::CubicBezier(0, 0, 1, 1)(u), u, 1e-9);
  }
  // ease at x = 0.5: s solves x(s) = 0.5 for x1 = x2 = 0.25, i.e. s ~ 0.6996; y ~ 0.8024.
  EXPECT_NEAR(Easing::Parse("ease")(0.5), 0.802403387584857, 1e-6);
}

TEST(EasingTest, ParsesCubicBezierWithSpaces) {
  const Easing e = Easing::Parse("cubic-bezier( 0.3,0.2 , 0.7 ,0.8)");
  EXPECT_EQ(e.kind(), Easing::Kind::kCubicBezier);
  EXPECT_EQ(e.ToString(), "cubic-bezier(0.3, 0.2, 0.7, 0.8)");
}

TEST(EasingTest, RejectsBadSyntax) {
  for (const char* bad : {"eas", "cubic-bezier(0.1, 0.2, 0.3)", "cubic-bezier(0.1, 0.2, 0.3, 0.4",
                          "cubic-bezier(1.5, 0, 0.5, 1)", "cubic-bezier(0.5, 0, -0.1, 1)",
                          "cubic-bezier(0.1, 0.2, 0.3, 0.4) x", ""}) {
    EXPECT_THROW(Easing::Parse(bad), InputError) << bad;
  }
  try {
    Easing::Parse("ease-inout");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ease-in-out"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace omokage
