// The synthetic actor's blinks against its true views: the eyes shut and half shut,
// with the head turned up to 20 degrees, scored in the eye region (each eye's outline
// widened by 6 px), where a blink shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/face_engine.h"
#include "eye_region.h"
#include "synthetic/truth_comparison.h"

namespace omokage {
namespace {

using testing::EyeRegionPsnr;

TEST(BlinkQuality, ShutAndHalfShutEyesAgainstTheTruth) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  std::printf("%6s %10s %10s %10s\n", "yaw", "open dB", "half dB", "shut dB");
  for (double yaw : {-20.0, 0.0, 20.0}) {
    const Pose pose{yaw, 0, 0};
    const double open = EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"neutral", 1}}));
    const double half =
        EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"neutral", 0.5}, {"blink", 0.5}}));
    const double shut = EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"blink", 1}}));
    std::printf("%6.0f %10.2f %10.2f %10.2f\n", yaw, open, half, shut);
    EXPECT_GE(shut, 28) << "yaw " << yaw;
    // The half-shut eye shows the open eye's iris and white, drawn about as well as the
    // open eye is (measured: open 22.6..23.6 dB, half 22.6..22.9 dB).
    EXPECT_GE(half, std::min(open, 22.0) - 0.5) << "yaw " << yaw;
  }
}

}  // namespace
}  // namespace omokage
