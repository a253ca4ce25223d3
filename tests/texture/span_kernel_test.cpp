#include "texture/span_kernel.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "texture/texture_source.h"
#include "texture_test_util.h"

namespace omokage {
namespace {

constexpr int kWidth = 40, kHeight = 6;  // the drawn area: rows of kWidth pixels

// What the rows leave in their buffers.
struct Drawn {
  std::vector<uint8_t> colour, coverage;
  std::vector<float> depth;
};

Drawn Draw(span::Path path, const std::vector<std::pair<int, int>>& spans,
           const std::vector<span::Sampler>& samplers, bool depth_test, const span::Plane& z) {
  Drawn d;
  d.colour.assign(4 * kWidth * kHeight, 7);
  d.coverage.assign(kWidth * kHeight, 0);
  d.depth.resize(kWidth * kHeight);
  for (size_t k = 0; k < d.depth.size(); ++k) d.depth[k] = (k % 3 == 0) ? -1e9f : 1e9f;
  std::vector<span::Row> rows;
  for (int y = 0; y < static_cast<int>(spans.size()); ++y) {
    const auto [x0, x1] = spans[y];
    const int at = y * kWidth + x0;
    rows.push_back({y, x0, x1, d.colour.data() + 4 * at, d.coverage.data() + at,
                    depth_test ? d.depth.data() + at : nullptr});
  }
  span::DrawRowsWith(path, rows.data(), static_cast<int>(rows.size()), samplers.data(),
                     static_cast<int>(samplers.size()), z);
  return d;
}

span::Sampler SamplerOf(const TextureSource& source, int view) {
  const cv::Mat& texels = source.texels(view);
  const cv::Size size = source.image_size(view);
  span::Sampler s{};
  s.texels = texels.ptr<uint8_t>(0);
  s.stride = static_cast<int32_t>(texels.step[0]);
  s.max_u = (size.width - 1) << span::kPositionBits;
  s.max_v = (size.height - 1) << span::kPositionBits;
  for (int16_t& w : s.weight) w = 1 << span::kWeightBits;  // whole: copied unweighted
  return s;
}

// Sets the sampler's weights: its share (out of 1 << kWeightBits) times a gain per channel.
void SetWeights(span::Sampler& s, int share, const double gain[3]) {
  for (int c = 0; c < 3; ++c) s.weight[c] = static_cast<int16_t>(std::lround(share * gain[c]));
  s.weight[3] = 0;
}

std::string NameOf(span::Path path) {
  switch (path) {
    case span::Path::kPortable:
      return "Portable";
    case span::Path::kAvx2:
      return "Avx2";
    case span::Path::kAvx512:
      return "Avx512";
  }
  return "Unknown";
}

class VectorPath : public ::testing::TestWithParam<span::Path> {};

TEST_P(VectorPath, GivesThePortablePathsPixels) {
  const span::Path path = GetParam();
  if (path > span::FastestPath()) GTEST_SKIP() << "this CPU has no " << NameOf(path);
  const cv::Size size(97, 61);
  const std::vector<cv::Mat> photos = {testing::MakePhoto(size, 31), testing::MakePhoto(size, 32),
                                       testing::MakePhoto(size, 33)};
  Eigen::MatrixX2d points(3, 2);
  points << 0, 0, 96, 0, 0, 60;
  const TextureSource source(photos, {points, points, points}, {{0, 1, 2}});
  std::mt19937 rng(5);
  // Positions reach beyond the photo (clamped), steps up to three texels per pixel.
  std::uniform_real_distribution<double> position(-8, 104), step(-3, 3), z(-3, 3);
  std::uniform_int_distribution<int> start(0, kWidth - 1), photos_used(1, 3);
  std::uniform_int_distribution<int> share(1, (1 << span::kWeightBits) / 2);
  // Colour gains over their whole range in a third of the trials (unit otherwise, so that
  // lone photos are copied whole), bright photos among them: sums beyond 255 are capped.
  std::uniform_real_distribution<double> gain(1 / span::kMaxGain, span::kMaxGain);
  for (int trial = 0; trial < 1500; ++trial) {
    std::vector<span::Sampler> samplers(photos_used(rng));
    int remaining = 1 << span::kWeightBits;
    for (size_t i = 0; i < samplers.size(); ++i) {
      span::Sampler& s = samplers[i];
      s = SamplerOf(source, static_cast<int>(i));
      // Small steps in half the trials: the common case of a face at about photo size.
      const double scale = trial % 2 ? 1 : 0.2;
      s.u = {scale * step(rng), scale * step(rng), position(rng)};
      s.v = {scale * step(rng), scale * step(rng), position(rng) * 0.6};
      const bool last = i + 1 == samplers.size();
      const int own = last ? remaining : std::min(share(rng), remaining - 1);
      remaining -= own;
      const bool gained = trial % 3 == 1;
      const double gains[3] = {gained ? gain(rng) : 1, gained ? gain(rng) : 1,
                               gained ? gain(rng) : 1};
      SetWeights(s, own, gains);
    }
    std::vector<std::pair<int, int>> spans;
    for (int y = 0; y < kHeight; ++y) {
      const int a = start(rng), b = start(rng);
      spans.emplace_back(std::min(a, b), std::max(a, b) + 1);
    }
    const bool depth_test = trial % 3 != 0;
    const span::Plane depth{0.37 * z(rng), 0.5 * z(rng), z(rng)};
    const Drawn simd = Draw(path, spans, samplers, depth_test, depth);
    const Drawn portable = Draw(span::Path::kPortable, spans, samplers, depth_test, depth);
    ASSERT_EQ(simd.coverage, portable.coverage) << "trial " << trial;
    ASSERT_EQ(simd.depth, portable.depth) << "trial " << trial;
    for (size_t k = 0; k < portable.coverage.size(); ++k) {
      if (!portable.coverage[k]) continue;
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(simd.colour[4 * k + c], portable.colour[4 * k + c])
            << "trial " << trial << " pixel " << k << " channel " << c;
      }
    }
  }
}

TEST_P(VectorPath, SamplersMarkedInsideGiveTheSamePixelsUnclamped) {
  const span::Path path = GetParam();
  if (path > span::FastestPath()) GTEST_SKIP() << "this CPU has no " << NameOf(path);
  const cv::Size size(97, 61);
  const std::vector<cv::Mat> photos = {testing::MakePhoto(size, 34), testing::MakePhoto(size, 35)};
  Eigen::MatrixX2d points(3, 2);
  points << 0, 0, 96, 0, 0, 60;
  const TextureSource source(photos, {points, points}, {{0, 1, 2}});
  std::mt19937 rng(6);
  // Over the rows' 40 pixels and the 15 past their ends the positions stay in
  // [1.7, 88] x [1.7, 58.3]: a texel or more inside, as `inside` asks.
  std::uniform_real_distribution<double> u_start(25, 70), v_start(20, 40), step(-0.3, 0.3);
  std::uniform_int_distribution<int> start(0, kWidth - 1), photos_used(1, 2);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<span::Sampler> samplers(photos_used(rng));
    for (size_t i = 0; i < samplers.size(); ++i) {
      span::Sampler& s = samplers[i];
      s = SamplerOf(source, static_cast<int>(i));
      s.u = {step(rng), step(rng), u_start(rng)};
      s.v = {step(rng), step(rng), v_start(rng)};
      const double gains[3] = {1, trial % 2 ? 0.8 : 1, trial % 2 ? 1.3 : 1};
      const int whole = 1 << span::kWeightBits;
      SetWeights(s, i == 0 ? whole / static_cast<int>(samplers.size()) : whole - whole / 2, gains);
    }
    std::vector<std::pair<int, int>> spans;
    for (int y = 0; y < kHeight; ++y) {
      const int a = start(rng), b = start(rng);
      spans.emplace_back(std::min(a, b), std::max(a, b) + 1);
    }
    const span::Plane depth{0, 0, 0};
    const Drawn clamped = Draw(span::Path::kPortable, spans, samplers, false, depth);
    for (span::Sampler& s : samplers) s.inside = true;
    const Drawn unclamped = Draw(path, spans, samplers, false, depth);
    ASSERT_EQ(unclamped.coverage, clamped.coverage) << "trial " << trial;
    ASSERT_EQ(unclamped.colour, clamped.colour) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(SpanKernel, VectorPath,
                         ::testing::Values(span::Path::kAvx2, span::Path::kAvx512),
                         [](const auto& param_info) { return NameOf(param_info.param); });

TEST(SpanKernel, AWholeTexelStepCopiesTheTexels) {
  const cv::Mat photo = testing::MakePhoto(cv::Size(50, 10), 34);
  Eigen::MatrixX2d points(3, 2);
  points << 0, 0, 49, 0, 0, 9;
  const TextureSource source({photo}, {points}, {{0, 1, 2}});
  span::Sampler s = SamplerOf(source, 0);
  s.u = {1, 0, 3};  // source = output + (3, 4)
  s.v = {0, 1, 4};
  for (span::Path path : {span::Path::kPortable, span::Path::kAvx2, span::Path::kAvx512}) {
    const Drawn d = Draw(path, {{2, 32}}, {s}, false, {0, 0, 0});
    for (int x = 2; x < 32; ++x) {
      const cv::Vec3b expected = photo.at<cv::Vec3b>(4, x + 3);
      for (int c = 0; c < 3; ++c) ASSERT_EQ(d.colour[4 * x + c], expected[c]) << x;
      ASSERT_EQ(d.coverage[x], 255);
    }
    EXPECT_EQ(d.coverage[1], 0);
    EXPECT_EQ(d.coverage[32], 0);
  }
}

}  // namespace
}  // namespace omokage
