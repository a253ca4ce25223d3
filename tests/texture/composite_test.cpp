#include "texture/composite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "texture/warp.h"
#include "texture_test_util.h"
#include "util/error.h"

namespace omokage {
namespace {

FaceLayer SquareLayer(cv::Rect roi, cv::Rect square, cv::Scalar colour) {
  FaceLayer layer;
  layer.roi = roi;
  layer.colour = cv::Mat(roi.size(), CV_8UC4, colour);
  layer.coverage = cv::Mat::zeros(roi.size(), CV_8U);
  layer.coverage(square - roi.tl()).setTo(255);
  return layer;
}

TEST(FaceAlpha, RampsFromTheBorderInwards) {
  const FaceLayer layer = SquareLayer({10, 10, 80, 80}, {20, 20, 60, 60}, cv::Scalar::all(255));
  const cv::Mat alpha = FaceAlpha(layer, 4.0);
  const auto at = [&](int x, int y) { return alpha.at<float>(y - 10, x - 10); };
  EXPECT_EQ(at(19, 50), 0.0f);           // outside
  EXPECT_NEAR(at(20, 50), 0.125, 1e-3);  // border pixel: (1 - 0.5) / 4
  EXPECT_EQ(at(50, 50), 1.0f);           // deep inside
  EXPECT_EQ(at(24, 50), 1.0f);           // 4.5 pixels in
  for (int x = 20; x < 25; ++x) EXPECT_LE(at(x, 50), at(x + 1, 50)) << x;  // monotone
  // Symmetric on the far side.
  EXPECT_NEAR(at(79, 50), at(20, 50), 1e-6);
  // Hard edge without feather.
  const cv::Mat hard = FaceAlpha(layer, 0);
  EXPECT_EQ(hard.at<float>(10, 10), 1.0f);
  EXPECT_EQ(hard.at<float>(9, 9), 0.0f);
}

TEST(FaceAlpha, TheCanvasEdgeIsNotASeam) {
  const FaceLayer layer = SquareLayer({0, 0, 60, 60}, {0, 0, 40, 60}, cv::Scalar::all(255));
  const cv::Mat alpha = FaceAlpha(layer, 3.0);
  EXPECT_EQ(alpha.at<float>(30, 0), 1.0f);   // left canvas edge: opaque
  EXPECT_EQ(alpha.at<float>(0, 10), 1.0f);   // top canvas edge
  EXPECT_LT(alpha.at<float>(30, 39), 0.5f);  // the real border at x = 40 is feathered
}

TEST(Composite, BlendsOverTheBackgroundAndLeavesTheRestAlone) {
  const cv::Size canvas(100, 80);
  cv::Mat background = testing::MakePhoto(canvas, 21);
  const FaceLayer layer = SquareLayer({30, 20, 50, 40}, {35, 25, 40, 30}, cv::Scalar(0, 0, 255));
  const cv::Mat out = Composite(layer, background, 3.0);
  ASSERT_EQ(out.size(), canvas);
  EXPECT_EQ(out.at<cv::Vec3b>(40, 55), cv::Vec3b(0, 0, 255));  // inside
  EXPECT_EQ(out.at<cv::Vec3b>(5, 5), background.at<cv::Vec3b>(5, 5));
  EXPECT_EQ(out.at<cv::Vec3b>(40, 34), background.at<cv::Vec3b>(40, 34));  // just outside
  // The border pixel is a mix, between background and face.
  const cv::Vec3b mixed = out.at<cv::Vec3b>(40, 35), bg = background.at<cv::Vec3b>(40, 35);
  EXPECT_GE(mixed[2], std::min<int>(bg[2], 255));
  EXPECT_LE(mixed[0], bg[0]);
  cv::Mat diff;
  cv::absdiff(out, background, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)(cv::Rect(0, 0, 3 * 100, 20))), 0);
  // The background passed in is untouched.
  EXPECT_NE(out.at<cv::Vec3b>(40, 55), background.at<cv::Vec3b>(40, 55));
}

// A blob with holes and notches, so the seam has every direction and short runs.
FaceLayer BlobLayer(cv::Rect roi, uint64_t seed) {
  FaceLayer layer;
  layer.roi = roi;
  cv::Mat bgr = testing::MakePhoto(roi.size(), seed);
  cv::cvtColor(bgr, layer.colour, cv::COLOR_BGR2BGRA);
  layer.coverage = cv::Mat::zeros(roi.size(), CV_8U);
  const cv::Point centre(roi.width / 2, roi.height / 2);
  cv::ellipse(layer.coverage, centre, cv::Size(roi.width / 2 - 3, roi.height / 2 - 3), 15, 0, 360,
              cv::Scalar(255), cv::FILLED);
  cv::circle(layer.coverage, centre + cv::Point(7, -5), 6, cv::Scalar(0), cv::FILLED);
  cv::rectangle(layer.coverage, cv::Rect(0, roi.height / 3, roi.width / 4, 3), cv::Scalar(0),
                cv::FILLED);
  return layer;
}

TEST(Composite, IsTheBlendByFaceAlphaAtAnyFeather) {
  const cv::Size canvas(160, 120);
  const cv::Mat background = testing::MakePhoto(canvas, 22);
  const FaceLayer layer = BlobLayer({13, 9, 117, 93}, 23);
  for (double feather : {0.0, 1.0, 3.0, 7.0, 8.0, 12.4}) {
    const cv::Mat out = Composite(layer, background, feather);
    const cv::Mat alpha = FaceAlpha(layer, feather);
    cv::Mat expected = background.clone();
    for (int y = 0; y < layer.roi.height; ++y) {
      for (int x = 0; x < layer.roi.width; ++x) {
        const float a = alpha.at<float>(y, x);
        if (layer.coverage.at<uint8_t>(y, x) == 0) continue;
        cv::Vec3b& px = expected.at<cv::Vec3b>(y + layer.roi.y, x + layer.roi.x);
        const cv::Vec4b face = layer.colour.at<cv::Vec4b>(y, x);
        for (int ch = 0; ch < 3; ++ch) {
          px[ch] = a >= 1 ? face[ch]
                          : static_cast<uint8_t>(
                                std::clamp(px[ch] + a * (face[ch] - px[ch]) + 0.5f, 0.0f, 255.0f));
        }
      }
    }
    cv::Mat diff;
    cv::absdiff(out, expected, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "feather " << feather;
  }
}

TEST(Composite, RowsSharedAmongThreadsGiveTheSameImage) {
  // Tall enough for four bands of rows, each starting its box sums afresh.
  const cv::Size canvas(200, 300);
  const cv::Mat background = testing::MakePhoto(canvas, 24);
  const FaceLayer layer = BlobLayer({11, 7, 171, 283}, 25);
  for (double feather : {0.0, 3.0, 12.4}) {
    const cv::Mat alone = Composite(layer, background, feather);
    for (int threads : {2, 4, 16}) {
      cv::Mat shared;
      CompositeInto(layer, background, feather, shared, threads);
      cv::Mat diff;
      cv::absdiff(alone, shared, diff);
      EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0)
          << "feather " << feather << ", " << threads << " threads";
    }
  }
}

TEST(Composite, AReusedOutputIsRewrittenWhole) {
  // Layers inside, at the top and at the bottom of the canvas: every row of the reused
  // output, above, beside and below the layer, must come from the new background.
  const cv::Size canvas(90, 70);
  const cv::Mat background = testing::MakePhoto(canvas, 26);
  for (const cv::Rect roi :
       {cv::Rect(20, 15, 50, 40), cv::Rect(0, 0, 60, 30), cv::Rect(30, 40, 60, 30)}) {
    const FaceLayer layer = BlobLayer(roi, 27);
    const cv::Mat fresh = Composite(layer, background, 3.0);
    cv::Mat reused(canvas, CV_8UC3, cv::Scalar(1, 2, 3));
    const uint8_t* buffer = reused.data;
    CompositeInto(layer, background, 3.0, reused);
    EXPECT_EQ(reused.data, buffer);
    cv::Mat diff;
    cv::absdiff(fresh, reused, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << roi;
  }
}

// Whether two images are the same in every byte.
bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  return cv::countNonZero(diff.reshape(1)) == 0;
}

TEST(CompositeFrame, PutsBackTheStaleRectangleAndWritesNothingElse) {
  const cv::Size size(120, 90);
  const cv::Mat background = testing::MakePhoto(size, 28);
  const FaceLayer layer = BlobLayer({30, 20, 60, 50}, 29);
  const cv::Mat expected = Composite(layer, background, 3.0);
  const cv::Vec3b marker(7, 8, 9);
  // Inside the roi, around it, beside it, apart from it, partly off the canvas, none.
  for (const cv::Rect stale :
       {cv::Rect(35, 25, 20, 20), cv::Rect(20, 10, 80, 70), cv::Rect(5, 30, 60, 10),
        cv::Rect(95, 0, 20, 15), cv::Rect(100, 70, 50, 50), cv::Rect()}) {
    for (int threads : {1, 2}) {
      cv::Mat canvas = background.clone();
      canvas(stale & cv::Rect(cv::Point(0, 0), size)).setTo(cv::Scalar(200, 0, 200));
      // Where neither the stale rectangle nor the face is, the canvas is left alone.
      const cv::Point untouched(2, 88);
      canvas.at<cv::Vec3b>(untouched) = marker;
      CompositeFrame(layer, Background{{}, background}, 3.0, stale, canvas, threads);
      EXPECT_EQ(canvas.at<cv::Vec3b>(untouched), marker) << stale;
      canvas.at<cv::Vec3b>(untouched) = background.at<cv::Vec3b>(untouched);
      EXPECT_TRUE(SameImage(canvas, expected)) << stale << ", " << threads << " threads";
    }
  }
}

TEST(CompositeFrame, AColourBackgroundIsThatColourEverywhere) {
  const cv::Size size(100, 140);
  const cv::Scalar colour(30, 140, 250);
  const cv::Mat plain(size, CV_8UC3, colour);
  for (const cv::Rect roi : {cv::Rect(10, 12, 70, 110), cv::Rect(0, 0, 0, 0)}) {
    // An empty layer, as WarpFace leaves it for a face wholly off the canvas.
    const FaceLayer layer = roi.area()
                                ? BlobLayer(roi, 30)
                                : FaceLayer{roi, cv::Mat(0, 0, CV_8UC4), cv::Mat(0, 0, CV_8U)};
    for (double feather : {0.0, 3.0, 12.4}) {
      cv::Mat canvas(size, CV_8UC3, cv::Scalar(1, 2, 3));  // stale all over
      CompositeFrame(layer, Background{colour, cv::Mat()}, feather, cv::Rect(cv::Point(0, 0), size),
                     canvas, 2);
      EXPECT_TRUE(SameImage(canvas, Composite(layer, plain, feather)))
          << roi << ", feather " << feather;
    }
  }
}

TEST(CompositeFrame, ACanvasMayBeItsOwnBackground) {
  const cv::Size size(90, 80);
  const cv::Mat background = testing::MakePhoto(size, 31);
  const FaceLayer layer = BlobLayer({15, 10, 60, 60}, 32);
  cv::Mat canvas = background.clone();
  CompositeInto(layer, canvas, 3.0, canvas);
  EXPECT_TRUE(SameImage(canvas, Composite(layer, background, 3.0)));
}

TEST(CompositeFrame, RefusesABackgroundOfAnotherSize) {
  const FaceLayer layer = BlobLayer({5, 5, 20, 20}, 33);
  cv::Mat canvas(40, 40, CV_8UC3, cv::Scalar::all(0));
  const Background small{{}, cv::Mat(30, 40, CV_8UC3, cv::Scalar::all(9))};
  EXPECT_THROW(CompositeFrame(layer, small, 3.0, cv::Rect(), canvas), Failure);
  const Background grey{{}, cv::Mat(40, 40, CV_8U, cv::Scalar::all(9))};
  EXPECT_THROW(CompositeFrame(layer, grey, 3.0, cv::Rect(), canvas), Failure);
}

}  // namespace
}  // namespace omokage
