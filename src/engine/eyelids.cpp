#include "engine/eyelids.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace omokage {

Eyelids EyelidsOf(const Actor& actor) {
  Eyelids lids;
  lids.blink_expression = actor.ExpressionIndex(kBlinkExpression);
  lids.open_expression = std::max(0, actor.ExpressionIndex("neutral"));
  if (lids.blink_expression == lids.open_expression) lids.blink_expression = -1;
  if (lids.blink_expression >= 0) return lids;
  const auto stable = [&](int i) {
    return std::find(actor.stable.begin(), actor.stable.end(), i) != actor.stable.end();
  };
  if (actor.point_count >= 68 && stable(36) && stable(45)) {
    // iBUG 68: upper lids 37, 38 and 43, 44 over lower lids 41, 40 and 47, 46. Closed
    // onto the points below them, the triangles inside an eye have no area (the meshes
    // `actor build` makes cut each eye between points above each other) and the lids'
    // skin covers it.
    lids.lid_pairs = {{37, 41}, {38, 40}, {43, 47}, {44, 46}};
  }
  return lids;
}

Eigen::VectorXd BlinkGeometryWeights(const Eyelids& lids, const Eigen::VectorXd& weights,
                                     double blink) {
  Eigen::VectorXd w = weights;
  if (lids.blink_expression < 0 || blink == 0) return w;
  const double sum = w.sum();
  // Added on the weights' own scale, so the engine's normalisation leaves it as meant.
  w[lids.blink_expression] += blink * sum;
  w[lids.open_expression] -= blink * sum;
  return w;
}

Eigen::VectorXd BlinkTextureWeights(const Eyelids& lids, const Eigen::VectorXd& weights,
                                    double blink) {
  if (lids.blink_expression < 0 || blink == 0) return weights;
  Eigen::VectorXd w = weights.cwiseMax(0.0);
  const double sum = w.sum();
  if (sum <= 0) return weights;
  w *= (1 - blink) / sum;
  w[lids.blink_expression] += blink;
  return w;
}

namespace {

// One eye of the iBUG 68 points, its chains listed left to right in the picture.
struct IbugEye {
  std::array<int, 4> upper;  // corner, two upper-lid points, corner
  std::array<int, 4> lower;  // corner, the two lower-lid points below, corner
  std::array<int, 5> brow;
};
constexpr IbugEye kIbugEyes[] = {{{36, 37, 38, 39}, {36, 41, 40, 39}, {17, 18, 19, 20, 21}},
                                 {{42, 43, 44, 45}, {42, 47, 46, 45}, {22, 23, 24, 25, 26}}};

// y of the polyline through `chain`'s points at x (held beyond its ends).
template <size_t N>
double ChainY(const Eigen::MatrixX2d& p, const std::array<int, N>& chain, double x) {
  if (x <= p(chain[0], 0)) return p(chain[0], 1);
  for (size_t i = 1; i < N; ++i) {
    const double x0 = p(chain[i - 1], 0), x1 = p(chain[i], 0);
    if (x <= x1) {
      const double f = x1 > x0 ? (x - x0) / (x1 - x0) : 1;
      return p(chain[i - 1], 1) + f * (p(chain[i], 1) - p(chain[i - 1], 1));
    }
  }
  return p(chain[N - 1], 1);
}

// Sets `px` to column x of `image` at height source_y (linear between rows), darkened
// by `shade`.
void SetPixel(const cv::Mat& image, double source_y, int x, double shade, cv::Vec3b& px) {
  const int ys = std::clamp(static_cast<int>(std::floor(source_y)), 0, image.rows - 2);
  const double f = std::clamp(source_y - ys, 0.0, 1.0);
  const cv::Vec3b a = image.at<cv::Vec3b>(ys, x), b = image.at<cv::Vec3b>(ys + 1, x);
  for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<uchar>(((1 - f) * a[c] + f * b[c]) * shade);
}

// The picture of `view` with its eyes shut. Over each eye, column by column, the lids'
// skin covers the open eye: down to the lower-lid line, the skin between the brow and
// a little above the eye's highest point, stretched; below it, down to a little below
// the eye's lowest point, the skin under the eye, mirrored upward (the points mark the
// lids' edges, and the open eye bulges past the lines between them and past its
// corners). Both meet at the lower-lid line, where a soft lash line is drawn; beyond
// the corners the columns fade back to the picture as it is.
cv::Mat ShutEyesPicture(const cv::Mat& image, const Eigen::MatrixX2d& p) {
  cv::Mat out = image.clone();
  for (const IbugEye& eye : kIbugEyes) {
    const double left = p(eye.upper[0], 0), right = p(eye.upper[3], 0);
    const double width = right - left;
    if (!(width > 1)) continue;  // a degenerate eye: nothing to close
    const double highest = std::min(p(eye.upper[1], 1), p(eye.upper[2], 1));
    const double lowest = std::max(p(eye.lower[1], 1), p(eye.lower[2], 1));
    const double beyond = 0.25 * width, fade = 0.3 * width;
    const auto taper_at = [&](double x, double reach, double over) {
      const double outside = std::max({left - reach - x, x - (right + reach), 0.0});
      return std::clamp(1 - outside / over, 0.0, 1.0);
    };
    const int x0 = std::max(0, static_cast<int>(std::floor(left - beyond - fade)));
    const int x1 = std::min(image.cols - 1, static_cast<int>(std::ceil(right + beyond + fade)));
    for (int x = x0; x <= x1; ++x) {
      const double taper = taper_at(x, beyond, fade);
      const double lash = 0.5 * taper_at(x, 0.05 * width, 0.1 * width);
      const double upper = ChainY(p, eye.upper, x), lower = ChainY(p, eye.lower, x);
      const double brow = ChainY(p, eye.brow, x);
      const double height = std::max(lowest - highest, 0.3 * width);
      const double top = brow + 0.3 * std::max(upper - brow, 0.0);  // the brow stays
      const double from = lower + taper * (highest - 0.2 * height - lower);
      const double to = lower + taper * (lowest + 0.15 * height - lower);
      if (!(lower - top > 1) || !(from > top)) continue;
      const int y0 = std::max(0, static_cast<int>(std::ceil(top)));
      const int y1 = std::min(image.rows - 1, static_cast<int>(std::floor(to)));
      const double lash_width = std::max(0.8, 0.03 * width);
      for (int y = y0; y <= y1; ++y) {
        const double source_y =
            y <= lower ? top + (y - top) * (from - top) / (lower - top) : 2 * to - y;
        const double d = (y - lower) / lash_width;
        SetPixel(image, source_y, x, 1 - lash * std::exp(-d * d), out.at<cv::Vec3b>(y, x));
      }
    }
  }
  return out;
}

}  // namespace

Actor WithBlinkPhotos(const Actor& actor) {
  const Eyelids lids = EyelidsOf(actor);
  if (lids.blink_expression >= 0 || lids.lid_pairs.empty()) return actor;
  Actor out = actor;
  out.expressions.push_back(kBlinkExpression);
  const int blink = static_cast<int>(out.expressions.size()) - 1;
  for (const ActorView& view : actor.views) {
    if (view.expression != lids.open_expression) continue;
    ActorView shut = view;
    shut.expression = blink;
    shut.image_file += " (eyes closed)";
    shut.points_file += " (eyes closed)";
    for (const auto& [upper, lower] : lids.lid_pairs)
      shut.points.row(upper) = view.points.row(lower);
    if (!view.image.empty()) shut.image = ShutEyesPicture(view.image, view.points);
    out.views.push_back(std::move(shut));
  }
  return out;
}

}  // namespace omokage
