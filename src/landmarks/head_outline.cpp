#include "landmarks/head_outline.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace omokage {
namespace {

// How high the forehead arc reaches at its middle, as a fraction of the chin's depth
// below the ear line (jaw ends 0-16): the face's thirds put the hair line about 0.7 of
// the eye-to-chin depth above the eyes; a little less keeps the arc on skin.
constexpr double kForeheadHeight = 0.62;
// The arc is a squared-off half ellipse ((1 - t^2)^(1/4), t along the ear line): high
// at the temples, so that it stays above the brows' outer ends, and its ends clear of the
// jaw's first points even when a turned head crowds them.

Eigen::RowVector2d Row(const Eigen::MatrixX2d& p, int i) { return p.row(i); }

}  // namespace

Eigen::MatrixX2d ExtendIbugPoints(const Eigen::MatrixX2d& ibug) {
  if (ibug.rows() != 68) throw Failure("ExtendIbugPoints wants the 68 iBUG points");
  Eigen::MatrixX2d out(kExtendedPointCount, 2);
  out.topRows(68) = ibug;
  const Eigen::RowVector2d a = Row(ibug, 0), b = Row(ibug, 16);
  Eigen::RowVector2d along = b - a;
  const double width = along.norm();
  if (!(width > 1e-6)) throw Failure("jaw ends coincide; cannot place the forehead");
  along /= width;
  // `up` points away from the chin, whatever the photo's roll.
  Eigen::RowVector2d up(along[1], -along[0]);
  if ((Row(ibug, 8) - a).dot(up) > 0) up = -up;
  const Eigen::RowVector2d middle = 0.5 * (a + b);
  const double chin_depth = std::max(-(Row(ibug, 8) - a).dot(up), 0.2 * width);
  for (int k = 1; k <= kForeheadPointCount; ++k) {
    const double side = (Row(ibug, k) - middle).dot(along);
    const double t = std::clamp(2.0 * side / width, -1.0, 1.0);  // -1 at point 0, +1 at 16
    const Eigen::RowVector2d foot = middle + side * along;
    const double height = kForeheadHeight * chin_depth * std::pow(std::max(1.0 - t * t, 0.01), 0.25);
    out.row(67 + k) = foot + height * up;
  }
  return out;
}

const std::vector<int>& DefaultStablePoints() {
  static const std::vector<int> stable = {36, 39, 42, 45, 30, 8};
  return stable;
}

Eigen::MatrixX3d AverageFaceStableMillimetres() {
  // Adult averages (anthropometric tables): outer eye corners 90 mm apart, inner 32 mm;
  // outer corners 12 mm behind the inner ones; nose tip 28 mm ahead of the inner
  // corners and 48 mm below them; chin (menton on the outline) 118 mm below, 2 mm ahead.
  Eigen::MatrixX3d q(6, 3);
  q << -45.0, 0.0, 12.0,  //
      -16.0, 1.0, 0.0,    //
      16.0, 1.0, 0.0,     //
      45.0, 0.0, 12.0,    //
      0.0, 48.0, -28.0,   //
      0.0, 118.0, -2.0;
  return q;
}

Eigen::MatrixX3d ScaledReference(const Eigen::MatrixX2d& frontal) {
  const std::vector<int>& stable = DefaultStablePoints();
  Eigen::MatrixX3d q = AverageFaceStableMillimetres();
  const double eyes_px = (Row(frontal, 45) - Row(frontal, 36)).norm();
  const double eyes_mm = (q.row(3) - q.row(0)).norm();
  q *= eyes_px / eyes_mm;
  Eigen::RowVector2d photo_centroid = Eigen::RowVector2d::Zero();
  for (int i : stable) photo_centroid += Row(frontal, i);
  photo_centroid /= static_cast<double>(stable.size());
  const Eigen::RowVector3d centroid = q.colwise().mean();
  for (Eigen::Index r = 0; r < q.rows(); ++r) {
    q(r, 0) += photo_centroid[0] - centroid[0];
    q(r, 1) += photo_centroid[1] - centroid[1];
    q(r, 2) -= centroid[2];  // depth about the centroid: the head turns about it
  }
  return q;
}

double FrontalOffset(const Eigen::MatrixX2d& ibug) {
  const Eigen::RowVector2d eyes_mid = 0.25 * (Row(ibug, 36) + Row(ibug, 39) + Row(ibug, 42) +
                                              Row(ibug, 45));
  const double eyes = (Row(ibug, 45) - Row(ibug, 36)).norm();
  if (!(eyes > 1e-6)) return 1e9;
  Eigen::RowVector2d along = (Row(ibug, 45) - Row(ibug, 36)) / eyes;
  return std::abs((Row(ibug, 30) - eyes_mid).dot(along)) / eyes;
}

}  // namespace omokage
