// Synthesized views against the synthetic actor's true views at novel poses and mixed
// expressions: PSNR and SSIM over the true face region, the synthesis drawn over the true
// view (the paper's Fig. 4). Prints the table; asserts the target mean PSNR of 30 dB and
// floors for the worst case measured on this code.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/face_engine.h"
#include "synthetic/truth_comparison.h"

namespace omokage {
namespace {

constexpr double kMeanPsnrTarget = 30.0;
// Measured mean: 32.87 dB (33.01 before the six photos of sad, afraid and disgusted: the
// rough depth from factorization is fitted over every photo, so even neutral shifts a
// little); 30.94 from the side photos alone, 30.65 before the weights counted
// foreshortening. The floor keeps that gain.
constexpr double kMeanPsnrFloor = 32.6;
// Floors a little under what this code measures (see the printed table).
constexpr double kWorstPsnrFloor = 28.8;  // measured worst: 29.05 dB (29.37 with 26 photos)
constexpr double kWorstSsimFloor = 0.91;  // measured worst: 0.920 (0.903 from the side photos)

struct Case {
  Pose pose;
  ExpressionMix mix;
};

std::string MixName(const ExpressionMix& mix) {
  std::string s;
  for (const auto& [name, w] : mix)
    s += (s.empty() ? "" : "+") + std::to_string(w).substr(0, 4) + name;
  return s;
}

TEST(SynthesisQuality, NovelPosesAndMixedExpressionsAgainstTheTruth) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  std::vector<Case> cases;
  for (double yaw : {-30.0, -15.0, 0.0, 15.0, 30.0}) {
    for (double pitch : {-20.0, 0.0, 20.0}) cases.push_back({{yaw, pitch, 0}, {{"neutral", 1}}});
  }
  cases.push_back({{10, 5, 0}, {{"neutral", 0.5}, {"smiling", 0.5}}});
  cases.push_back({{-20, -10, 0}, {{"smiling", 1}}});
  cases.push_back({{0, 10, 0}, {{"smiling", 0.5}, {"angry", 0.5}}});
  cases.push_back({{25, 0, 0}, {{"angry", 1}}});
  cases.push_back({{-5, 0, 5}, {{"neutral", 0.5}, {"surprised", 0.5}}});
  double worst_psnr = 1e9, worst_ssim = 1e9, total_psnr = 0;
  std::printf("%6s %6s %6s  %-28s %8s %7s\n", "yaw", "pitch", "roll", "expression", "PSNR dB",
              "SSIM");
  for (const Case& c : cases) {
    const TruthComparison s = CompareWithTruth(actor, engine, c.pose, c.mix);
    std::printf("%6.0f %6.0f %6.0f  %-28s %8.2f %7.4f\n", c.pose.yaw, c.pose.pitch, c.pose.roll,
                MixName(c.mix).c_str(), s.psnr, s.ssim);
    worst_psnr = std::min(worst_psnr, s.psnr);
    worst_ssim = std::min(worst_ssim, s.ssim);
    total_psnr += s.psnr;
  }
  std::printf("mean PSNR %.2f dB, worst PSNR %.2f dB, worst SSIM %.4f\n", total_psnr / cases.size(),
              worst_psnr, worst_ssim);
  EXPECT_GE(total_psnr / cases.size(), kMeanPsnrTarget);
  EXPECT_GE(total_psnr / cases.size(), kMeanPsnrFloor);
  EXPECT_GE(worst_psnr, kWorstPsnrFloor);
  EXPECT_GE(worst_ssim, kWorstSsimFloor);
}

}  // namespace
}  // namespace omokage
