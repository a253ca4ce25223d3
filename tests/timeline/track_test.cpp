#include "timeline/track.h"

#include <gtest/gtest.h>

#include <cmath>

namespace omokage {
namespace {

TrackKey Key(double time, double value, Easing ease = Easing::Linear()) {
  return {time, Eigen::VectorXd::Constant(1, value), ease};
}

TEST(TrackTest, HoldsBeforeTheFirstAndAfterTheLastKey) {
  const Track track({Key(1, 10), Key(3, 30)}, false);
  EXPECT_EQ(track.At(0)[0], 10);
  EXPECT_EQ(track.At(1)[0], 10);
  EXPECT_EQ(track.At(3)[0], 30);
  EXPECT_EQ(track.At(100)[0], 30);
  EXPECT_DOUBLE_EQ(track.At(2)[0], 20);
}

TEST(TrackTest, SingleKeyIsConstant) {
  const Track track({Key(2, 5)}, true);
  for (double t : {0.0, 2.0, 9.0}) EXPECT_EQ(track.At(t)[0], 5);
}

TEST(TrackTest, EachSegmentUsesItsStartKeysEasing) {
  const Easing in = Easing::Parse("ease-in");
  const Track track({Key(0, 0, in), Key(1, 10, Easing::Step()), Key(2, 20)}, false);
  EXPECT_NEAR(track.At(0.5)[0], 10 * in(0.5), 1e-12);
  EXPECT_EQ(track.At(1.5)[0], 10);  // step holds
  EXPECT_EQ(track.At(1.999)[0], 10);
  EXPECT_EQ(track.At(2)[0], 20);
}

TEST(TrackTest, VectorChannelsInterpolatePerComponent) {
  TrackKey a{0, Eigen::Vector3d(1, 0, 0), Easing::Linear()};
  TrackKey b{2, Eigen::Vector3d(0, 0, 1), Easing::Linear()};
  const Track track({a, b}, false);
  const Eigen::VectorXd mid = track.At(0.5);
  EXPECT_NEAR(mid[0], 0.75, 1e-12);
  EXPECT_NEAR(mid[2], 0.25, 1e-12);
  EXPECT_NEAR(mid.sum(), 1, 1e-12);  // weights summing to 1 stay so
}

// Velocity by central differences.
double Velocity(const Track& track, double t, double h = 1e-5) {
  return (track.At(t + h)[0] - track.At(t - h)[0]) / (2 * h);
}

TEST(TrackTest, SmoothTrackHasContinuousVelocityAtEveryKey) {
  // An uneven head turn: -30 -> 10 -> 30 -> 0 at uneven times.
  const Track smooth({Key(0, -30), Key(1, 10), Key(3.5, 30), Key(4, 0)}, true);
  const Track eased({Key(0, -30), Key(1, 10), Key(3.5, 30), Key(4, 0)}, false);
  for (double t : {1.0, 3.5}) {
    const double before = (smooth.At(t)[0] - smooth.At(t - 1e-4)[0]) / 1e-4;
    const double after = (smooth.At(t + 1e-4)[0] - smooth.At(t)[0]) / 1e-4;
    EXPECT_NEAR(before, after, 0.05 * (1 + std::abs(before))) << "at key " << t;
    // The piecewise-linear track jumps there.
    const double lin_before = (eased.At(t)[0] - eased.At(t - 1e-4)[0]) / 1e-4;
    const double lin_after = (eased.At(t + 1e-4)[0] - eased.At(t)[0]) / 1e-4;
    EXPECT_GT(std::abs(lin_before - lin_after), 1) << "at key " << t;
  }
  // Starts and ends at rest, so it joins the holds without a jump.
  EXPECT_NEAR(Velocity(smooth, 1e-4), 0, 0.1);
  EXPECT_NEAR(Velocity(smooth, 4 - 1e-4), 0, 1);
}

TEST(TrackTest, SmoothTrackPassesThroughKeysWithoutOvershoot) {
  const std::vector<double> times = {0, 0.5, 2, 2.2, 5};
  const std::vector<double> values = {0, 30, 30, -10, 20};
  std::vector<TrackKey> keys;
  for (size_t i = 0; i < times.size(); ++i) keys.push_back(Key(times[i], values[i]));
  const Track track(keys, true);
  for (size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(track.At(times[i])[0], values[i], 1e-12);
  for (size_t i = 0; i + 1 < times.size(); ++i) {
    const double lo = std::min(values[i], values[i + 1]), hi = std::max(values[i], values[i + 1]);
    for (int k = 1; k < 50; ++k) {
      const double t = times[i] + (times[i + 1] - times[i]) * k / 50.0;
      const double v = track.At(t)[0];
      EXPECT_GE(v, lo - 1e-9) << t;
      EXPECT_LE(v, hi + 1e-9) << t;
    }
  }
  // A flat stretch (30 -> 30) stays flat.
  EXPECT_NEAR(track.At(1.2)[0], 30, 1e-12);
}

}  // namespace
}  // namespace omokage
