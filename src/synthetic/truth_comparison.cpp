#include "synthetic/truth_comparison.h"

#include <algorithm>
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

// `mix` with the synthetic actor's eyes turned by `gaze`: its eyes_* expressions turn its
// eyeballs by their weights' sum exactly (head_expressions.h), so their differences from
// neutral, added as the engine adds them, are that gaze.
ExpressionMix TrueMix(const ExpressionMix& mix, const Eigen::Vector2d& gaze) {
  if (gaze.isZero()) return mix;
  Actor names;
  names.expressions = SyntheticExpressionNames();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.expressions.size()));
  for (const auto& [name, weight] : mix) w[names.ExpressionIndex(name)] += weight;
  w = GazeGeometryWeights(GazeExpressionsOf(names), w, gaze);
  ExpressionMix out;
  for (Eigen::Index e = 0; e < w.size(); ++e) {
    if (w[e] != 0) out.emplace_back(names.expressions[static_cast<size_t>(e)], w[e]);
  }
  return out;
}

}  // namespace

TruthComparison CompareWithTruth(const Actor& actor, const FaceEngine& engine, const Pose& pose,
                                 const ExpressionMix& mix, const Eigen::Vector2d& gaze) {
  TruthComparison c;
  c.truth = RenderTrueView(pose, TrueMix(mix, gaze), actor.views.at(0).image.cols);
  FaceRequest r;
  r.gaze = gaze;
  r.target = engine.geometry().TargetFromPose(pose);
  r.expression_weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actor.expressions.size()));
  for (const auto& [name, w] : mix) {
    const int e = actor.ExpressionIndex(name);
    if (e < 0) throw InputError("the actor has no expression '" + name + "'");
    r.expression_weights[e] = w;
  }
  r.threads = 2;
  // Over black and over white: where the two differ by less than half the range, the
  // person covers more than half of the pixel.
  r.background.colour = cv::Scalar(0, 0, 0);
  const cv::Mat over_black = engine.Render(r);
  r.background.colour = cv::Scalar(255, 255, 255);
  const cv::Mat over_white = engine.Render(r);
  cv::Mat difference;
  cv::absdiff(over_white, over_black, difference);
  cv::cvtColor(difference, difference, cv::COLOR_BGR2GRAY);
  c.coverage = difference < 128;
  // The face as the paper's Fig. 4 shows it: over the true view itself, so that only
  // the face's own pixels are scored.
  r.background.image = c.truth.image;
  const cv::Mat over_truth = engine.Render(r);
  c.psnr = PsnrInside(over_truth, c.truth.image, c.truth.face);
  c.ssim = SsimInside(over_truth, c.truth.image, c.truth.face);
  r.background.image = TrueBackground(c.truth.image.cols);
  c.synthesized = engine.Render(r);
  c.person_psnr = PsnrInside(c.synthesized, c.truth.image, c.truth.mask | c.coverage);
  c.matte_iou = cv::countNonZero(c.coverage & c.truth.mask) /
                static_cast<double>(std::max(1, cv::countNonZero(c.coverage | c.truth.mask)));
  return c;
}

}  // namespace omokage
