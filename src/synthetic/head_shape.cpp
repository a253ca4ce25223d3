#include "synthetic/head_shape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace omokage::synthetic {
namespace {

double SmoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Parameter spacing: dense (weight 1) over the face, sparse (0.3) elsewhere, as a
// cumulative table so that s(theta), t(phi) and their inverses are monotone and cheap.
class SpacingTable {
 public:
  SpacingTable(double lo, double hi, double dense_lo, double dense_hi) : lo_(lo), hi_(hi) {
    cumulative_.resize(kSteps + 1);
    cumulative_[0] = 0;
    const double step = (hi - lo) / kSteps;
    auto density = [&](double a) {
      return 0.3 + 0.7 * SmoothStep(dense_lo - 0.25, dense_lo + 0.05, a) *
                       (1 - SmoothStep(dense_hi - 0.05, dense_hi + 0.25, a));
    };
    for (int i = 1; i <= kSteps; ++i) {
      const double a0 = lo + (i - 1) * step;
      cumulative_[i] = cumulative_[i - 1] + 0.5 * step * (density(a0) + density(a0 + step));
    }
    for (double& c : cumulative_) c /= cumulative_.back();
  }
  /// Parameter in [0, 1] of angle `a`.
  double ParamOf(double a) const {
    const double f = std::clamp((a - lo_) / (hi_ - lo_), 0.0, 1.0) * kSteps;
    const int i = std::min(static_cast<int>(f), kSteps - 1);
    return cumulative_[i] + (f - i) * (cumulative_[i + 1] - cumulative_[i]);
  }
  /// Angle of parameter `p` in [0, 1].
  double AngleOf(double p) const {
    p = std::clamp(p, 0.0, 1.0);
    const int i = static_cast<int>(std::clamp<std::ptrdiff_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), p) - cumulative_.begin() - 1, 0,
        kSteps - 1));
    const double span = cumulative_[i + 1] - cumulative_[i];
    const double f = span > 0 ? (p - cumulative_[i]) / span : 0;
    return lo_ + (i + f) * (hi_ - lo_) / kSteps;
  }

 private:
  static constexpr int kSteps = 8192;
  double lo_, hi_;
  std::vector<double> cumulative_;
};

const SpacingTable& ThetaTable() {
  static const SpacingTable table(-kPi, kPi, -1.35, 1.35);
  return table;
}
const SpacingTable& PhiTable() {
  static const SpacingTable table(-kPi / 2, kPi / 2, -0.85, 1.2);
  return table;
}

double RadiusX(double phi) { return 0.76 * (1 - 0.21 * SmoothStep(0.1, 1.15, phi)); }
double RadiusY(double phi) { return phi < 0 ? 1.0 : 0.95; }
double RadiusZ(double theta) { return 0.905 - 0.065 * std::cos(theta); }

double Gauss(double x, double y, double cx, double cy, double sx, double sy) {
  const double dx = (x - cx) / sx, dy = (y - cy) / sy;
  return std::exp(-(dx * dx + dy * dy));
}
// Mirrored pair of bumps at (+-cx, cy).
double GaussPair(double x, double y, double cx, double cy, double sx, double sy) {
  return Gauss(x, y, cx, cy, sx, sy) + Gauss(x, y, -cx, cy, sx, sy);
}

// The nose: a ridge from the brow to the tip, a rounded tip and the wings.
double NoseHeight(double x, double y) {
  const double top = -0.16;
  double ridge = 0;
  if (y < kNoseTipY) {
    const double f = std::clamp((y - top) / (kNoseTipY - top), 0.0, 1.0);
    ridge = 0.035 + 0.19 * std::pow(f, 1.6);
    if (y < top) ridge = 0.035 * std::exp(-std::pow((y - top) / 0.06, 2));
  } else {
    ridge = 0.225 * std::exp(-std::pow((y - kNoseTipY) / 0.032, 2));
  }
  const double f = std::clamp((y - top) / (kNoseTipY - top), 0.0, 1.0);
  const double width = 0.05 + 0.04 * f;
  return ridge * std::exp(-x * x / (width * width)) +
         0.04 * Gauss(x, y, 0, kNoseTipY - 0.01, 0.05, 0.04) +
         0.075 * GaussPair(x, y, 0.078, 0.228, 0.04, 0.034);
}

// Height of the face over the base ellipsoid, toward the camera (model units).
double FaceHeight(double x, double y) {
  double h = NoseHeight(x, y);
  h += 0.05 * Gauss(x, y, 0, -0.255, 0.42, 0.055) - 0.02 * Gauss(x, y, 0, -0.16, 0.05, 0.05);
  h -= 0.055 * GaussPair(x, y, kEyeX, kEyeY, 0.11, 0.07);
  h += 0.045 * GaussPair(x, y, 0.36, 0.1, 0.12, 0.09);
  h += 0.02 * GaussPair(x, y, 0.3, 0.33, 0.12, 0.1);
  h += 0.065 * Gauss(x, y, 0, 0.47, 0.21, 0.14);
  h += 0.028 * Gauss(x, y, 0, 0.44, 0.13, 0.028) + 0.032 * Gauss(x, y, 0, 0.515, 0.115, 0.032);
  h -= 0.006 * Gauss(x, y, 0, 0.36, 0.012, 0.04);
  h += 0.004 * GaussPair(x, y, 0.022, 0.36, 0.01, 0.04);
  h -= 0.02 * Gauss(x, y, 0, 0.615, 0.1, 0.028);
  h += 0.06 * Gauss(x, y, 0, 0.79, 0.11, 0.08);
  h += 0.035 * Gauss(x, y, 0, -0.6, 0.35, 0.25);
  h -= 0.03 * GaussPair(x, y, 0.56, -0.33, 0.1, 0.12);
  h -= 0.012 * GaussPair(x, y, 0.22, 0.36, 0.03, 0.09);  // nasolabial folds
  return h;
}

double SmoothMin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

// z of the face (base plus features, no eyes) at design coordinates on the front.
double FaceZ(const Eigen::Vector2d& design) {
  const Eigen::Vector2d st = ParamsOfDesign(design);
  const double theta = ThetaOfS(st.x()), phi = PhiOfT(st.y());
  return -RadiusZ(theta) * std::cos(theta) * std::cos(phi) - FaceHeight(design.x(), design.y());
}

}  // namespace

double ThetaOfS(double s) { return ThetaTable().AngleOf(s); }
double PhiOfT(double t) { return PhiTable().AngleOf(t); }
double SOfTheta(double theta) { return ThetaTable().ParamOf(theta); }
double TOfPhi(double phi) { return PhiTable().ParamOf(phi); }

Eigen::Vector2d DesignOf(double theta, double phi) {
  return {RadiusX(phi) * std::sin(theta) * std::cos(phi), RadiusY(phi) * std::sin(phi)};
}

Eigen::Vector2d ParamsOfDesign(const Eigen::Vector2d& design) {
  const double phi = std::asin(std::clamp(design.y() / RadiusY(design.y()), -1.0, 1.0));
  const double theta =
      std::asin(std::clamp(design.x() / (RadiusX(phi) * std::cos(phi)), -1.0, 1.0));
  return {SOfTheta(theta), TOfPhi(phi)};
}

double MouthLineY(double x) {
  const double u = x / kMouthHalfWidth;
  return kMouthY + 0.006 * std::min(u * u, 4.0);
}

double MouthGapAt(double x) {
  const double u = std::abs(x) / kMouthHalfWidth;
  return u >= 1 ? 0 : kMouthGap * std::pow(1 - u * u, 0.7);
}

double UpperLipBorderY(double x) {
  const double u = std::min(std::abs(x) / kMouthHalfWidth, 1.0);
  const double bow = 0.006 * std::exp(-std::pow((std::abs(x) - 0.032) / 0.022, 2)) -
                     0.004 * std::exp(-std::pow(x / 0.014, 2));
  return MouthLineY(x) - MouthGapAt(x) - (0.026 * std::sqrt(1 - u * u) + bow * (1 - u));
}

double LowerLipBorderY(double x) {
  const double u = std::min(std::abs(x) / kMouthHalfWidth, 1.0);
  return MouthLineY(x) + MouthGapAt(x) + 0.036 * std::pow(1 - u * u, 0.6);
}

double BrowY(double x) {
  const double u = (std::abs(x) - 0.26) / 0.2;
  return -0.262 - 0.032 * (1 - u * u) + 0.01 * u;
}

namespace {
// Position along the eye, -1 at the inner corner, +1 at the outer corner.
double EyeU(double x, int side) { return (x - side * kEyeX) * side / kEyeHalfWidth; }
double EyeCornerLineY(double u) { return kEyeY - 0.012 * u; }
}  // namespace

double UpperLidY(double x, int side) {
  const double u = std::clamp(EyeU(x, side), -1.0, 1.0);
  return EyeCornerLineY(u) - kEyeUpper * std::pow(1 - u * u, 0.6) * (1 - 0.18 * u);
}

double LowerLidY(double x, int side) {
  const double u = std::clamp(EyeU(x, side), -1.0, 1.0);
  return EyeCornerLineY(u) + kEyeLower * std::pow(1 - u * u, 0.75) * (1 + 0.15 * u);
}

double EyeHoleValue(const Eigen::Vector2d& design, int side, double lid_closure) {
  const double u = EyeU(design.x(), side);
  const double y = design.y();
  // The skin is a coarse grid: a cell's rows of the opening fold onto the lower lid line
  // exactly, but a cell across that line keeps a sliver of it open unless the opening
  // ends a cell above the line.
  const double closure = std::clamp(lid_closure, 0.0, 1.0);
  const double lower = LowerLidY(design.x(), side) - 0.02 * closure;
  return std::max({std::abs(u) - (1 - 0.3 * closure), (UpperLidY(design.x(), side) - y) / kEyeUpper,
                   (y - lower) / kEyeLower});
}

bool IsHole(const Eigen::Vector2d& design, double lid_closure) {
  if (std::abs(design.y() - kEyeY) < 0.1) {
    return EyeHoleValue(design, design.x() < 0 ? -1 : 1, lid_closure) < 0;
  }
  if (std::abs(design.x()) >= kMouthHalfWidth) return false;
  return std::abs(design.y() - MouthLineY(design.x())) < MouthGapAt(design.x());
}

Eigen::Vector3d EyeballCentre(int side) {
  static const double front_z = FaceZ({kEyeX, kEyeY}) - 0.002;
  return {side * kEyeX, kEyeY + 0.004, front_z + kEyeballRadius};
}

double HairAmount(double theta, double phi) {
  // Hairline latitude by |longitude|: low forehead line, temples, over the ears, nape.
  static const std::array<std::array<double, 2>, 7> kLine = {{{0.0, -0.70},
                                                              {0.6, -0.62},
                                                              {1.05, -0.42},
                                                              {1.3, -0.3},
                                                              {1.75, -0.22},
                                                              {2.3, 0.45},
                                                              {kPi, 0.62}}};
  const double a = std::abs(theta);
  double line = kLine.back()[1];
  for (size_t i = 1; i < kLine.size(); ++i) {
    if (a <= kLine[i][0]) {
      const double f = SmoothStep(kLine[i - 1][0], kLine[i][0], a);
      line = kLine[i - 1][1] + f * (kLine[i][1] - kLine[i - 1][1]);
      break;
    }
  }
  return 1 - SmoothStep(line - 0.05, line + 0.02, phi);
}

Eigen::Vector3d SkinPosition(double s, double t) {
  const double theta = ThetaOfS(s), phi = PhiOfT(t);
  const Eigen::Vector2d design = DesignOf(theta, phi);
  const double x = design.x(), y = design.y();
  const double front = SmoothStep(0.25, 0.7, std::cos(theta) * std::cos(phi));
  double z = -RadiusZ(theta) * std::cos(theta) * std::cos(phi) - front * FaceHeight(x, y);
  double y_out = y;
  // The lip band is folded shut in the neutral face: it opens when the jaw drops.
  const double gap = MouthGapAt(x);
  if (gap > 0 && front > 0) {
    const double e = y - MouthLineY(x);
    const double squeeze = 0.9 * gap;
    const double ae = std::abs(e);
    const double shift =
        ae < gap ? e * squeeze / gap
                 : (e > 0 ? 1 : -1) * squeeze * std::exp(-std::pow((ae - gap) / 0.05, 2));
    y_out -= front * shift;
    if (ae < gap) z += front * 0.01 * (1 - (e / gap) * (e / gap));
  }
  // Lids hug the eyeballs.
  for (int side : {-1, 1}) {
    const Eigen::Vector3d c = EyeballCentre(side);
    const double r2 =
        kEyeballRadius * kEyeballRadius - std::pow(x - c.x(), 2) - std::pow(y - c.y(), 2);
    if (r2 > 0 && front > 0) {
      const double lid = c.z() - std::sqrt(r2) - 0.007;
      z = z + front * (SmoothMin(z, lid, 0.025) - z);
    }
  }
  Eigen::Vector3d p(x, y_out, z);
  const double hair = HairAmount(theta, phi);
  if (hair > 0) {
    const Eigen::Vector3d radial(std::sin(theta) * std::cos(phi), std::sin(phi),
                                 -std::cos(theta) * std::cos(phi));
    p += radial * (0.035 * hair);
  }
  return p;
}

}  // namespace omokage::synthetic
