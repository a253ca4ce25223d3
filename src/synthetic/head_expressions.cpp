#include "synthetic/head_expressions.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/pose.h"
#include "synthetic/head_shape.h"

namespace omokage::synthetic {
namespace {

// Amounts of the basis fields, model units (a head is ~1.5 wide).
struct Amounts {
  double jaw = 0;              // lower lip, chin and lower teeth down
  double upper_lip = 0;        // upper lip up
  double corner_out = 0;       // mouth corners outward (negative: inward, rounding)
  double corner_up = 0;        // mouth corners up
  double corner_back = 0;      // mouth corners into the face
  double lips_forward = 0;     // pout
  double cheek_up = 0;         // cheeks up and forward
  double lower_lid_up = 0;     // lower lids up (squint)
  double upper_lid_up = 0;     // upper lids up (wide eyes); negative lowers them
  double brow_up = 0;          // brows up; negative down
  double brow_in = 0;          // brows toward the nose
  double inner_brow_down = 0;  // inner brow ends down (frown)
  double lip_press = 0;        // lips thinned against each other
  double lip_tuck = 0;         // lower lip up and back under the upper teeth
  double nostril = 0;          // nostrils flare
  double tongue_up = 0;        // tongue tip up behind the upper teeth
  double lids_closed = 0;      // upper lids down onto the lower lids (1: shut)
  // The basic emotions' own fields (docs/method.md, "The synthetic actor's expressions"):
  // broader than the visemes' mouth fields, so that a strong pull stretches the skin
  // around it instead of folding it.
  double corner_pull = 0;      // AU12: mouth corners up, out and back along the cheek
  double corner_down = 0;      // AU15: mouth corners down
  double lip_stretch = 0;      // AU20: mouth corners outward, the lips drawn thin
  double inner_brow_up = 0;    // AU1: inner brow ends up
  double nose_wrinkle = 0;     // AU9: the skin beside the nose and the nose wings up
  double upper_lip_raise = 0;  // AU10: the upper lip up, baring the upper teeth
  // Where the eyes look, degrees: the eyeballs turn about their centres (a rotation, not
  // a displacement field, so that mixes turn them by the mixed angle exactly).
  double gaze_yaw = 0;
  double gaze_pitch = 0;
};

constexpr size_t kExpressionCount = 19;

const std::array<Amounts, kExpressionCount>& ExpressionAmounts() {
  static const std::array<Amounts, kExpressionCount> kAmounts = [] {
    std::array<Amounts, kExpressionCount> a{};
    // smiling (happiness): cheeks raised, lower lids pushed up (AU6), the corners pulled
    // up and back (AU12), the lips a little parted.
    a[1].corner_pull = 0.075, a[1].cheek_up = 0.04, a[1].lower_lid_up = 0.016;
    a[1].upper_lip = 0.006, a[1].jaw = 0.012;
    // angry: brows lowered and drawn together (AU4), lids tightened (AU7), lips pressed
    // (AU24), nostrils flared.
    a[2].brow_up = -0.03, a[2].brow_in = 0.03, a[2].inner_brow_down = 0.05;
    a[2].lower_lid_up = 0.013, a[2].upper_lid_up = -0.006, a[2].lip_press = 0.011;
    a[2].nostril = 0.012, a[2].corner_up = -0.012;
    // surprised: brows up (AU1+2), upper lids up (AU5), jaw dropped (AU26).
    a[3].brow_up = 0.065, a[3].upper_lid_up = 0.024, a[3].jaw = 0.085, a[3].corner_out = -0.015;
    // mouth_a
    a[4].jaw = 0.11, a[4].upper_lip = 0.012, a[4].corner_out = -0.01;
    // mouth_e
    a[5].jaw = 0.035, a[5].corner_out = 0.035, a[5].corner_up = 0.008, a[5].upper_lip = 0.01;
    a[5].corner_back = 0.012;
    // mouth_o
    a[6].jaw = 0.07, a[6].corner_out = -0.05, a[6].lips_forward = 0.03, a[6].upper_lip = 0.006;
    // mouth_u
    a[7].jaw = 0.03, a[7].corner_out = -0.07, a[7].lips_forward = 0.045;
    // mouth_m
    a[8].lip_press = 0.009, a[8].corner_out = 0.006;
    // mouth_f
    a[9].jaw = 0.02, a[9].lip_tuck = 0.022, a[9].upper_lip = 0.012;
    // mouth_l
    a[10].jaw = 0.05, a[10].tongue_up = 1, a[10].upper_lip = 0.006;
    // blink
    a[11].lids_closed = 1;
    // sad: inner brows up and drawn together (AU1+4), upper lids drooping, mouth corners
    // down (AU15).
    a[12].inner_brow_up = 0.06, a[12].brow_in = 0.014, a[12].brow_up = -0.008;
    a[12].upper_lid_up = -0.008, a[12].corner_down = 0.05;
    // afraid: brows up and drawn together (AU1+2+4), upper lids up (AU5), lips stretched
    // (AU20), the jaw a little dropped.
    a[13].brow_up = 0.04, a[13].inner_brow_up = 0.028, a[13].brow_in = 0.022;
    a[13].upper_lid_up = 0.022, a[13].lip_stretch = 0.06, a[13].jaw = 0.02;
    // disgusted: nose wrinkled (AU9), upper lip raised (AU10), brows a little lowered,
    // cheeks and lower lids pushed up.
    a[14].nose_wrinkle = 0.03, a[14].upper_lip_raise = 0.06, a[14].cheek_up = 0.015;
    a[14].inner_brow_down = 0.02, a[14].brow_up = -0.01, a[14].lower_lid_up = 0.01;
    a[14].corner_down = 0.01;
    // The eyes turned by kGazeStep (engine/gaze.h) without the head: the irises to the
    // picture's left, right, up and down.
    a[15].gaze_yaw = -kGazeStep;
    a[16].gaze_yaw = kGazeStep;
    // Looking up or down, the lids go with the eyes, so the iris stays between them.
    a[17].gaze_pitch = kGazeStep, a[17].upper_lid_up = 0.014, a[17].lower_lid_up = 0.004;
    a[18].gaze_pitch = -kGazeStep, a[18].upper_lid_up = -0.02, a[18].lower_lid_up = -0.02;
    return a;
  }();
  return kAmounts;
}

// How far above the upper lid line the skin follows it down when the lids close (the
// lid up to below the brow), design units.
constexpr double kLidStretch = 0.1;
// How far below the lower lid line the skin gives way to the shut upper lid.
constexpr double kLowerPush = 0.03;

double SmoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double Gauss(double x, double y, double cx, double cy, double sx, double sy) {
  const double dx = (x - cx) / sx, dy = (y - cy) / sy;
  return std::exp(-(dx * dx + dy * dy));
}

// How much a skin point follows the jaw: 0 above the lips, 1 below, a linear ramp across
// the lip band so that it opens evenly.
double JawWeight(const Eigen::Vector2d& d, const Eigen::Vector3d& neutral) {
  const double e = d.y() - MouthLineY(d.x());
  const double gap = MouthGapAt(d.x());
  double v = gap > 0 && std::abs(e) < gap ? (e + gap) / (2 * gap)
                                          : SmoothStep(-0.02, 0.02, e + (e > 0 ? gap : -gap));
  v *= 1 - SmoothStep(0.33, 0.62, std::abs(d.x()));
  v *= 1 - SmoothStep(-0.25, 0.15, neutral.z());
  return v;
}

// Vertical closeness to the lips, 1 at the band edge and fading over `reach`.
double LipWeight(const Eigen::Vector2d& d, double reach) {
  const double e = std::abs(d.y() - MouthLineY(d.x())) - MouthGapAt(d.x());
  return std::exp(-std::pow(std::max(e, 0.0) / reach, 2)) *
         (1 - SmoothStep(kMouthHalfWidth - 0.02, kMouthHalfWidth + 0.06, std::abs(d.x())));
}

// The upper lid drawn down over the eyeball onto the lower lid, `amount` 1 shut. The lid
// line comes down by the opening's height, the skin above it stretching after it (less
// the nearer the brow), and the cut-away opening between the lids folds onto the lower
// lid line. The skin slides over the neutral skin's own surface, which hugs the eyeball,
// and a little in front of it: a lid has thickness, and mixed halfway (a half blink) the
// straight path between the open and shut places must not sink into the ball.
Eigen::Vector3d LidClosing(double amount, const Eigen::Vector3d& n, const Eigen::Vector2d& d) {
  const double x = d.x(), y = d.y();
  const int side = x < 0 ? -1 : 1;
  const double upper = UpperLidY(x, side), lower = LowerLidY(x, side);
  const double u = (x - side * kEyeX) * side / kEyeHalfWidth;
  const bool front = n.z() < -0.3;
  if (!front || std::abs(u) >= 1 || y > lower + kLowerPush || y < upper - kLidStretch) {
    return Eigen::Vector3d::Zero();
  }
  // Shut, the upper lid's edge tucks a little past the lower one and presses it down
  // (the lower lid's skin gives way below), so that along every line down the face the
  // skin keeps its order: nothing folds over, no sliver of the opening stays.
  constexpr double kOverlap = 0.008;
  double drop = 0;
  if (y > lower) {
    drop = kOverlap * (1 - SmoothStep(0, kLowerPush, y - lower));
  } else if (y >= upper) {
    drop = lower - y + kOverlap;
  } else {
    drop = (lower - upper + kOverlap) * (1 - SmoothStep(0, kLidStretch, upper - y));
  }
  if (drop <= 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector2d st = ParamsOfDesign({x, y + drop});
  const double forward = y > lower ? 0 : 0.004 * drop / (lower - upper + kOverlap);
  const double z = SkinPosition(st.x(), st.y()).z() - forward;
  return amount * Eigen::Vector3d(0, drop, z - n.z());
}

// The emotions' mouth fields (AU10, 12, 15, 20). Each reaches about as far as it pulls
// twice over, so that the skin it drags stretches without folding.
Eigen::Vector3d EmotionMouthDisplacement(const Amounts& a, const Eigen::Vector2d& d, double jaw) {
  const double x = d.x(), y = d.y();
  const int side = x < 0 ? -1 : 1;
  const double corner_y = MouthLineY(kMouthHalfWidth);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  // The zygomatic pull: up, out and into the face, along the cheek.
  out += a.corner_pull * Gauss(x, y, side * kMouthHalfWidth, corner_y, 0.09, 0.1) *
         Eigen::Vector3d(side * 0.5, -1, 0.4);
  out += a.corner_down * Gauss(x, y, side * kMouthHalfWidth, corner_y + 0.01, 0.085, 0.09) *
         Eigen::Vector3d(side * 0.15, 1, 0);
  out += a.lip_stretch * Gauss(x, y, side * kMouthHalfWidth, corner_y, 0.1, 0.08) *
         Eigen::Vector3d(side, 0.1, 0.2);
  // The upper lip lifts as a whole (above the mouth line, as the jaw weight ramps across
  // the lip band), the skin up to the nose following less and less.
  const double above =
      y >= UpperLipBorderY(x) ? 1.0 : std::exp(-std::pow((UpperLipBorderY(x) - y) / 0.1, 2));
  out += a.upper_lip_raise * (1 - jaw) * above * (1 - SmoothStep(0.1, 0.26, std::abs(x))) *
         Eigen::Vector3d(0, -1, -0.2);
  return out;
}

Eigen::Vector3d SkinDisplacement(const Amounts& a, const Eigen::Vector3d& n,
                                 const Eigen::Vector2d& d) {
  const double x = d.x(), y = d.y();
  const int side = x < 0 ? -1 : 1;
  const double e = y - MouthLineY(x);
  const double jaw = JawWeight(d, n);
  Eigen::Vector3d out = a.jaw * jaw * Eigen::Vector3d(0, 1, 0.25);
  out.y() -= a.upper_lip * LipWeight(d, 0.035) * (1 - jaw);
  const double corner = Gauss(x, y, side * kMouthHalfWidth, MouthLineY(x), 0.075, 0.065);
  out += corner * Eigen::Vector3d(side * a.corner_out, -a.corner_up, a.corner_back);
  out.z() -= a.lips_forward * Gauss(x, y, 0, kMouthY, 0.15, 0.075);
  const double cheek = Gauss(x, y, side * 0.3, 0.2, 0.11, 0.1);
  out += cheek * Eigen::Vector3d(0, -a.cheek_up, -0.5 * a.cheek_up);
  // Lids: along the lid lines, zero at the eye corners.
  const double u = (x - side * kEyeX) * side / kEyeHalfWidth;
  const double along = std::max(0.0, 1 - u * u);
  const double lower = std::exp(-std::pow((y - LowerLidY(x, side)) / 0.03, 2));
  const double upper = std::exp(-std::pow((y - UpperLidY(x, side)) / 0.03, 2));
  out.y() -= along * (a.lower_lid_up * lower + a.upper_lid_up * upper);
  const double brow = Gauss(x, y, side * 0.27, -0.27, 0.17, 0.09);
  out += brow * Eigen::Vector3d(-side * a.brow_in, -a.brow_up, 0);
  out.y() += a.inner_brow_down * Gauss(x, y, side * 0.12, -0.27, 0.09, 0.09);
  out.y() -= a.inner_brow_up * Gauss(x, y, side * 0.13, -0.28, 0.08, 0.1);
  // Lips thin toward the mouth line (never across it).
  const double lip_band = std::abs(e) < MouthGapAt(x) ? 0 : LipWeight(d, 0.03);
  out += a.lip_press * lip_band * Eigen::Vector3d(0, e > 0 ? -1 : 1, 0.5);
  out += a.lip_tuck * LipWeight(d, 0.05) * jaw * Eigen::Vector3d(0, -1, 1.3);
  out.x() += side * a.nostril * Gauss(x, y, side * 0.08, 0.23, 0.04, 0.04);
  if (a.lids_closed != 0) out += LidClosing(a.lids_closed, n, d);
  out += EmotionMouthDisplacement(a, d, jaw);
  out.y() -= a.nose_wrinkle * (Gauss(x, y, side * 0.06, 0.12, 0.05, 0.07) +
                               Gauss(x, y, side * 0.1, 0.23, 0.05, 0.05));
  return out;
}

}  // namespace

const std::vector<std::string>& ExpressionNames() {
  static const std::vector<std::string> kNames = {
      "neutral",   "smiling",   "angry",      "surprised", "mouth_a",  "mouth_e", "mouth_o",
      "mouth_u",   "mouth_m",   "mouth_f",    "mouth_l",   "blink",    "sad",     "afraid",
      "disgusted", "eyes_left", "eyes_right", "eyes_up",   "eyes_down"};
  return kNames;
}

Eigen::Vector2d GazeDegrees(const Eigen::VectorXd& weights) {
  Eigen::Vector2d gaze = Eigen::Vector2d::Zero();
  for (Eigen::Index e = 0; e < weights.size(); ++e) {
    const Amounts& a = ExpressionAmounts().at(static_cast<size_t>(e));
    gaze += weights[e] * Eigen::Vector2d(a.gaze_yaw, a.gaze_pitch);
  }
  return gaze;
}

Eigen::Matrix3d EyeRotation(const Eigen::Vector2d& degrees) {
  return CameraFromHead(Pose{degrees.x(), degrees.y(), 0});
}

double LidClosure(const Eigen::VectorXd& weights) {
  double closure = 0;
  for (Eigen::Index e = 0; e < weights.size(); ++e) {
    closure += weights[e] * ExpressionAmounts().at(static_cast<size_t>(e)).lids_closed;
  }
  return std::clamp(closure, 0.0, 1.0);
}

double StillFalloff(int expression) {
  // Closed lids meet right up to the eye corners, one of which is a stable point.
  return ExpressionAmounts().at(expression).lids_closed != 0 ? 0.015 : 0.07;
}

Eigen::Vector3d ExpressionDisplacement(int expression, Part part, const Eigen::Vector3d& neutral,
                                       const Eigen::Vector2d& design) {
  const Amounts& a = ExpressionAmounts().at(expression);
  const Eigen::Vector3d jaw_move = a.jaw * Eigen::Vector3d(0, 1, 0.25);
  switch (part) {
    case Part::kSkin:
      return SkinDisplacement(a, neutral, design);
    case Part::kMouth:
      return jaw_move * SmoothStep(-0.04, 0.04, neutral.y() - kMouthY);
    case Part::kLowerTeeth:
      return jaw_move + a.lip_tuck * Eigen::Vector3d(0, -0.3, 0);
    case Part::kTongue: {
      static const double lips_z =
          SkinPosition(ParamsOfDesign({0, kMouthY}).x(), ParamsOfDesign({0, kMouthY}).y()).z();
      // The front of the tongue (nearer the lips) lifts.
      const double tip = SmoothStep(lips_z + 0.1, lips_z + 0.04, neutral.z());
      return jaw_move + a.tongue_up * tip * Eigen::Vector3d(0, -0.045 - a.jaw, -0.01);
    }
    default:
      return Eigen::Vector3d::Zero();
  }
}

}  // namespace omokage::synthetic
