// The analytic shape of the synthetic head, in model units (head half-width ~0.76,
// crown at y ~ -1, chin at y ~ 0.9; X right, Y down, Z away from the camera).
//
// The skin is one surface over a parameter square (s, t) in [0, 1]^2: longitude
// theta(s) (0 = facing the camera) and latitude phi(t) (Y down), spaced densely over the
// face. "Design" coordinates are the xy of the undeformed base ellipsoid at (s, t): the
// eyes, lips, brows and holes are drawn there, so they stay attached to the skin however
// it deforms.
#pragma once

#include <Eigen/Core>

namespace omokage::synthetic {

constexpr double kPi = 3.14159265358979323846;

// Feature layout in design coordinates (model units).
constexpr double kEyeX = 0.285;  // eye centres at (+-kEyeX, kEyeY)
constexpr double kEyeY = -0.11;
constexpr double kEyeHalfWidth = 0.118;
constexpr double kEyeUpper = 0.05;  // almond half-heights above and below the corners
constexpr double kEyeLower = 0.034;
constexpr double kEyeballRadius = 0.15;
constexpr double kMouthY = 0.475;
constexpr double kMouthHalfWidth = 0.165;
constexpr double kMouthGap = 0.016;  // half-height of the lip band (the mouth hole)
constexpr double kNoseTipY = 0.225;

// The ears: flat ellipsoids at (+-kEarX, kEarY, kEarZ), turned kEarTurn (radians) about
// Y so that their outer faces look a little forward.
constexpr double kEarX = 0.765, kEarY = 0.015, kEarZ = 0.08;
constexpr double kEarRadiusX = 0.03, kEarRadiusY = 0.135, kEarRadiusZ = 0.085;
constexpr double kEarTurn = 0.45;
// The neck: an elliptic cylinder about the vertical line x = 0, z = kNeckZ, from inside
// the head (y = kNeckTop) down into the shirt.
constexpr double kNeckRadiusX = 0.39, kNeckRadiusZ = 0.36, kNeckZ = 0.1, kNeckTop = 0.3;
// The shoulders: an ellipsoid in a dark shirt about (0, kShouldersY, kShouldersZ), the
// neck coming out of its top.
constexpr double kShouldersY = 1.85, kShouldersZ = 0.15;
constexpr double kShouldersRadiusX = 1.0, kShouldersRadiusY = 0.42, kShouldersRadiusZ = 0.45;

/// Longitude and latitude (radians) of parameters (s, t).
double ThetaOfS(double s);
double PhiOfT(double t);
/// Inverses of ThetaOfS / PhiOfT (bisection; exact to ~1e-15).
double SOfTheta(double theta);
double TOfPhi(double phi);

/// Design coordinates: base ellipsoid xy at angles (theta, phi).
Eigen::Vector2d DesignOf(double theta, double phi);
/// Parameters (s, t) of the front-facing skin point with design coordinates `design`.
Eigen::Vector2d ParamsOfDesign(const Eigen::Vector2d& design);

/// Neutral skin position at parameters (s, t), model units.
Eigen::Vector3d SkinPosition(double s, double t);

/// Signed distance-like value of the eye hole at design coordinates (negative inside);
/// `side` is -1 for the eye on the image left, +1 right. Closing lids (`lid_closure`
/// 0 open .. 1 shut) also narrow the hole from its corners, where the lids meet first
/// and where the skin by the stable outer eye corner is held still.
double EyeHoleValue(const Eigen::Vector2d& design, int side, double lid_closure = 0);
/// Design y of the upper and lower lid lines at design x (inside the eye's x range).
double UpperLidY(double x, int side);
double LowerLidY(double x, int side);
/// Half-height of the lip band at design x (0 beyond the corners).
double MouthGapAt(double x);
/// Design y of the mouth line at design x.
double MouthLineY(double x);
/// Design y of the outer lip borders (the edge of the lip colour) at design x.
double UpperLipBorderY(double x);
double LowerLipBorderY(double x);
/// Design y of the middle of the eyebrow at design x (brows span |x| in [0.1, 0.46]).
double BrowY(double x);
/// True where the skin is cut away: eye openings and the lip band.
bool IsHole(const Eigen::Vector2d& design, double lid_closure = 0);

/// The eyeball centre (model units) of `side`.
Eigen::Vector3d EyeballCentre(int side);

/// Hairline: design y above which (smaller y) the head is covered by hair, at angles.
double HairAmount(double theta, double phi);

}  // namespace omokage::synthetic
