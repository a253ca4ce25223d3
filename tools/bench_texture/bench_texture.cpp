// ms per frame of texture synthesis (warp + blend + composite) at 512x512 and
// 1920x1080 with 2 and 8 photos, against the straightforward approach measured in the
// same run: per triangle and photo, cv::warpAffine of the triangle's bounding box,
// masked by the filled triangle, blended in float. Both draw a sequence of frames into
// one canvas, as a render does, the face moving a few pixels from one frame to the next:
// only where the last face was is the background put back.
//   bench_texture --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//                 --benchmark_enable_random_interleaving=true
// (interleaving the repetitions makes a ratio of two benchmarks fair on a machine whose
// speed drifts while other work runs).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "texture/composite.h"
#include "texture/texture_source.h"
#include "texture/warp.h"

namespace omokage {
namespace {

// A face-like scene: a 10 x 9 grid mesh (90 points, 144 triangles) over an ellipse-ish
// region of 55% x 80% of the frame; each photo sees it slightly differently.
struct Scene {
  std::vector<cv::Mat> images;
  std::vector<Eigen::MatrixX2d> points;
  TriangleMesh mesh;
  Eigen::MatrixX2d output[2];  // the face in even and in odd frames
  Eigen::VectorXd weights, depth;
  cv::Mat background;
  cv::Size size;
};

Eigen::MatrixX2d FacePoints(cv::Size size, std::mt19937& rng, double jitter) {
  const int cols = 10, rows = 9;
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  Eigen::MatrixX2d p(cols * rows, 2);
  const double w = 0.55 * size.width * std::min(1.0, size.height / double(size.width) * 1.6);
  const double h = 0.8 * size.height;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double u = c / double(cols - 1) - 0.5, v = r / double(rows - 1) - 0.5;
      const double squeeze = 1 - 0.5 * v * v;  // narrower towards the chin and forehead
      p.row(r * cols + c) << size.width / 2.0 + w * u * squeeze + noise(rng) * w / cols,
          size.height / 2.0 + h * v + noise(rng) * h / rows;
    }
  }
  return p;
}

Scene MakeScene(cv::Size size, int photos) {
  Scene s;
  s.size = size;
  std::mt19937 rng(42);
  for (int i = 0; i < photos; ++i) {
    cv::Mat image(size, CV_8UC3);
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
    cv::GaussianBlur(image, image, cv::Size(7, 7), 2);
    s.images.push_back(image);
    s.points.push_back(FacePoints(size, rng, 0.15));
  }
  for (int r = 0; r + 1 < 9; ++r) {
    for (int c = 0; c + 1 < 10; ++c) {
      const int p = r * 10 + c;
      s.mesh.push_back({p, p + 1, p + 10});
      s.mesh.push_back({p + 1, p + 11, p + 10});
    }
  }
  s.output[0] = FacePoints(size, rng, 0.15);
  s.output[1] = s.output[0].rowwise() + Eigen::RowVector2d(4, 3);
  s.weights = Eigen::VectorXd::Constant(photos, 1.0 / photos);  // every photo contributes
  s.depth = Eigen::VectorXd::Zero(s.output[0].rows());
  s.background = cv::Mat(size, CV_8UC3, cv::Scalar(40, 80, 120));
  return s;
}

cv::Size SizeOf(int64_t code) { return code == 0 ? cv::Size(512, 512) : cv::Size(1920, 1080); }

// Ours: WarpFace + Composite. Args: size (0: 512x512, 1: 1920x1080), photos, threads.
void BM_Scanline(benchmark::State& state) {
  const Scene s = MakeScene(SizeOf(state.range(0)), static_cast<int>(state.range(1)));
  const TextureSource source(s.images, s.points, s.mesh);
  WarpRequest request{s.output[0], s.weights, s.depth, s.size, static_cast<int>(state.range(2))};
  const Background backdrop{{}, s.background};
  FaceLayer layer;
  cv::Mat frame(s.size, CV_8UC3);
  WarpFace(source, request, layer);  // builds the photos' texels, as a render's first frame
  cv::Rect stale(cv::Point(0, 0), s.size);
  int index = 0;
  for (auto _ : state) {
    request.points = s.output[index++ % 2];
    WarpFace(source, request, layer);
    CompositeFrame(layer, backdrop, 3.0, stale, frame, request.threads);
    stale = layer.roi;
    benchmark::DoNotOptimize(frame.data);
  }
  state.SetLabel("ms/frame = real_time");
}

// The straightforward approach, single-threaded, as most face-morphing code does it,
// with the face at `output`; `stale` is the box the last face covered, put back first.
void BaselineFrame(const Scene& s, const Eigen::MatrixX2d& output, cv::Rect& stale, cv::Mat& out) {
  s.background(stale).copyTo(out(stale));
  stale = cv::Rect();
  for (const Triangle& t : s.mesh) {
    std::vector<cv::Point2f> dst(3);
    for (int k = 0; k < 3; ++k) dst[k] = cv::Point2f(output(t[k], 0), output(t[k], 1));
    const cv::Rect box = cv::boundingRect(dst) & cv::Rect(0, 0, s.size.width, s.size.height);
    if (box.area() == 0) continue;
    stale |= box;
    std::vector<cv::Point2f> local(3);
    std::vector<cv::Point> corners(3);
    for (int k = 0; k < 3; ++k) {
      local[k] = dst[k] - cv::Point2f(box.x, box.y);
      corners[k] = cv::Point(cvRound(local[k].x), cvRound(local[k].y));
    }
    cv::Mat blended = cv::Mat::zeros(box.size(), CV_32FC3), warped;
    for (size_t i = 0; i < s.images.size(); ++i) {
      std::vector<cv::Point2f> src(3);
      for (int k = 0; k < 3; ++k) src[k] = cv::Point2f(s.points[i](t[k], 0), s.points[i](t[k], 1));
      const cv::Mat m = cv::getAffineTransform(src, local);
      cv::warpAffine(s.images[i], warped, m, box.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
      warped.convertTo(warped, CV_32FC3);
      blended += s.weights[i] * warped;
    }
    cv::Mat mask = cv::Mat::zeros(box.size(), CV_32FC3);
    cv::fillConvexPoly(mask, corners, cv::Scalar(1, 1, 1), cv::LINE_AA);
    cv::Mat region;
    out(box).convertTo(region, CV_32FC3);
    region = region.mul(cv::Scalar(1, 1, 1) - mask) + blended.mul(mask);
    region.convertTo(out(box), CV_8UC3);
  }
}

void BM_WarpAffineBaseline(benchmark::State& state) {
  const Scene s = MakeScene(SizeOf(state.range(0)), static_cast<int>(state.range(1)));
  cv::Mat out(s.size, CV_8UC3);
  cv::Rect stale(cv::Point(0, 0), s.size);
  int index = 0;
  for (auto _ : state) {
    BaselineFrame(s, s.output[index++ % 2], stale, out);
    benchmark::DoNotOptimize(out.data);
  }
}

void Sizes(benchmark::internal::Benchmark* b, bool threads) {
  for (int size : {0, 1}) {
    for (int photos : {2, 8}) {
      if (threads) {
        for (int t : {1, 2, 4}) b->Args({size, photos, t});
      } else {
        b->Args({size, photos});
      }
    }
  }
  // On a shared machine the fastest repetition is the least disturbed one.
  b->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->ComputeStatistics("min", [](const std::vector<double>& v) {
        return *std::min_element(v.begin(), v.end());
      });
}

BENCHMARK(BM_Scanline)
    ->Apply([](auto* b) { Sizes(b, true); }) -> ArgNames({"hd", "photos", "threads"});
BENCHMARK(BM_WarpAffineBaseline)
    ->Apply([](auto* b) { Sizes(b, false); }) -> ArgNames({"hd", "photos"});

}  // namespace
}  // namespace omokage

BENCHMARK_MAIN();
