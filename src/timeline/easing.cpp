#include "timeline/easing.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "util/error.h"

namespace omokage {
namespace {

const char kEasingHelp[] =
    "use linear, ease, ease-in, ease-out, ease-in-out, step or cubic-bezier(x1, y1, x2, y2) "
    "with x1 and x2 in [0, 1] and y1 and y2 in [-10, 10]";

// Bezier component with end points 0 and 1: 3(1-s)^2 s a + 3(1-s) s^2 b + s^3.
double Bezier(double s, double a, double b) {
  const double r = 1 - s;
  return 3 * r * r * s * a + 3 * r * s * s * b + s * s * s;
}

double BezierSlope(double s, double a, double b) {
  const double r = 1 - s;
  return 3 * r * r * a + 6 * r * s * (b - a) + 3 * s * s * (1 - b);
}

}  // namespace

Easing Easing::CubicBezier(double x1, double y1, double x2, double y2) {
  // y beyond +-10 overshoots the keyframes by more than 4 times their difference: no
  // easing means that, and far beyond it the interpolated values overflow to infinity.
  constexpr double kMaxY = 10;
  if (!(x1 >= 0 && x1 <= 1 && x2 >= 0 && x2 <= 1) || !(std::abs(y1) <= kMaxY) ||
      !(std::abs(y2) <= kMaxY)) {
    std::ostringstream os;
    os << "cubic-bezier(" << x1 << ", " << y1 << ", " << x2 << ", " << y2
       << ") is not a valid easing: x1 and x2 must be in [0, 1] and y1, y2 in [-10, 10]";
    throw InputError(os.str());
  }
  Easing e;
  e.kind_ = Kind::kCubicBezier;
  e.x1_ = x1, e.y1_ = y1, e.x2_ = x2, e.y2_ = y2;
  return e;
}

Easing Easing::Step() {
  Easing e;
  e.kind_ = Kind::kStep;
  return e;
}

Easing Easing::Parse(const std::string& text) {
  if (text == "linear") return Linear();
  if (text == "ease") return CubicBezier(0.25, 0.1, 0.25, 1.0);
  if (text == "ease-in") return CubicBezier(0.42, 0.0, 1.0, 1.0);
  if (text == "ease-out") return CubicBezier(0.0, 0.0, 0.58, 1.0);
  if (text == "ease-in-out") return CubicBezier(0.42, 0.0, 0.58, 1.0);
  if (text == "step") return Step();
  if (text.rfind("cubic-bezier", 0) == 0) {
    double v[4];
    char close = 0, extra = 0;
    const int n = std::sscanf(text.c_str(), "cubic-bezier ( %lf , %lf , %lf , %lf %c %c", &v[0],
                              &v[1], &v[2], &v[3], &close, &extra);
    if (n == 5 && close == ')') return CubicBezier(v[0], v[1], v[2], v[3]);
    throw InputError("bad easing '" + text +
                     "': write cubic-bezier(x1, y1, x2, y2) with four "
                     "numbers, e.g. cubic-bezier(0.42, 0, 0.58, 1)");
  }
  throw InputError("unknown easing '" + text + "'; " + kEasingHelp);
}

double Easing::SolveForX(double x) const {
  // x(s) is monotone on [0, 1] since x1, x2 are in [0, 1]: Newton from s = x, then
  // bisection when Newton stalls on a flat slope.
  double s = x;
  for (int i = 0; i < 8; ++i) {
    const double err = Bezier(s, x1_, x2_) - x;
    if (std::abs(err) < 1e-12) return s;
    const double slope = BezierSlope(s, x1_, x2_);
    if (std::abs(slope) < 1e-6) break;
    s -= err / slope;
    if (s < 0 || s > 1) break;
  }
  double lo = 0, hi = 1;
  s = x;
  for (int i = 0; i < 60; ++i) {
    if (Bezier(s, x1_, x2_) < x) {
      lo = s;
    } else {
      hi = s;
    }
    s = 0.5 * (lo + hi);
  }
  return s;
}

double Easing::operator()(double u) const {
  if (!(u > 0)) return 0;  // also NaN
  if (u >= 1) return 1;
  switch (kind_) {
    case Kind::kLinear:
      return u;
    case Kind::kStep:
      return 0;
    case Kind::kCubicBezier:
      return Bezier(SolveForX(u), y1_, y2_);
  }
  return u;
}

std::string Easing::ToString() const {
  switch (kind_) {
    case Kind::kLinear:
      return "linear";
    case Kind::kStep:
      return "step";
    case Kind::kCubicBezier: {
      std::ostringstream os;
      os << "cubic-bezier(" << x1_ << ", " << y1_ << ", " << x2_ << ", " << y2_ << ")";
      return os.str();
    }
  }
  return "linear";
}

std::ostream& operator<<(std::ostream& os, const Easing& easing) { return os << easing.ToString(); }

}  // namespace omokage
