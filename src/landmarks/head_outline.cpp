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
    const double height =
        kForeheadHeight * chin_depth * std::pow(std::max(1.0 - t * t, 0.01), 0.25);
    out.row(67 + k) = foot + height * up;
  }
  return out;
}

}  // namespace omokage
