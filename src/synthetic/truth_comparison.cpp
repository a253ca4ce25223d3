#include "synthetic/truth_comparison.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "util/error.h"

namespace omokage {
namespace {

double PsnrInside(const cv::Mat& out, const cv::Mat& truth, const cv::Mat& mask) {
  cv::Mat diff;
  cv::absdiff(out, truth, diff);
  diff.convertTo(diff, CV_64F);
  diff = diff.mul(diff);
  const cv::Scalar sum = cv::sum(diff.setTo(0, mask == 0));
  const double mse = (sum[0] + sum[1] + sum[2]) / (3.0 * cv::countNonZero(mask));
  return mse == 0 ? 99.0 : 10 * std::log10(255.0 * 255.0 / mse);
}

double SsimInside(const cv::Mat& out, const cv::Mat& truth, const cv::Mat& mask) {
  cv::Mat x, y;
  cv::cvtColor(out, x, cv::COLOR_BGR2GRAY);
  cv::cvtColor(truth, y, cv::COLOR_BGR2GRAY);
  x.convertTo(x, CV_64F);
  y.convertTo(y, CV_64F);
  const auto blur = [](const cv::Mat& m) {
    cv::Mat b;
    cv::GaussianBlur(m, b, cv::Size(11, 11), 1.5);
    return b;
  };
  const cv::Mat mx = blur(x), my = blur(y);
  const cv::Mat sxx = blur(x.mul(x)) - mx.mul(mx), syy = blur(y.mul(y)) - my.mul(my);
  const cv::Mat sxy = blur(x.mul(y)) - mx.mul(my);
  const double c1 = 6.5025, c2 = 58.5225;  // (0.01 * 255)^2, (0.03 * 255)^2
  const cv::Mat num = (2 * mx.mul(my) + c1).mul(2 * sxy + c2);
  const cv::Mat den = (mx.mul(mx) + my.mul(my) + c1).mul(sxx + syy + c2);
  cv::Mat ssim;
  cv::divide(num, den, ssim);
  return cv::mean(ssim, mask)[0];
}

}  // namespace

TruthComparison CompareWithTruth(const Actor& actor, const FaceEngine& engine, const Pose& pose,
                                 const ExpressionMix& mix) {
  TruthComparison c;
  c.truth = RenderTrueView(pose, mix, actor.views.at(0).image.cols);
  FaceRequest r;
  r.target = engine.geometry().TargetFromPose(pose);
  r.expression_weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actor.expressions.size()));
  for (const auto& [name, w] : mix) {
    const int e = actor.ExpressionIndex(name);
    if (e < 0) throw InputError("the actor has no expression '" + name + "'");
    r.expression_weights[e] = w;
  }
  r.background.image = c.truth.image;
  r.threads = 2;
  c.synthesized = engine.Render(r);
  c.psnr = PsnrInside(c.synthesized, c.truth.image, c.truth.mask);
  c.ssim = SsimInside(c.synthesized, c.truth.image, c.truth.mask);
  return c;
}

}  // namespace omokage
