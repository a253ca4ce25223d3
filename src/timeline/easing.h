// CSS easing functions (linear, ease, ease-in, ease-out, ease-in-out,
// cubic-bezier(x1, y1, x2, y2), step): how a segment between two keyframes is paced.
#pragma once

#include <ostream>
#include <string>

namespace omokage {

class Easing {
 public:
  enum class Kind { kLinear, kCubicBezier, kStep };

  /// Linear by default.
  Easing() = default;
  static Easing Linear() { return Easing(); }
  /// CSS cubic-bezier: control points (0,0), (x1,y1), (x2,y2), (1,1); x1, x2 in [0, 1].
  static Easing CubicBezier(double x1, double y1, double x2, double y2);
  /// Holds the segment's start value until its end.
  static Easing Step();

  /// Parses a CSS name or `cubic-bezier(x1, y1, x2, y2)`; InputError (no location: the
  /// caller adds it) naming the accepted forms otherwise.
  static Easing Parse(const std::string& text);

  /// Eased progress for linear progress `u` (clamped to [0, 1]); 0 -> 0 and 1 -> 1
  /// (a step stays 0 until u reaches 1).
  double operator()(double u) const;

  Kind kind() const { return kind_; }
  /// The CSS text, e.g. "cubic-bezier(0.42, 0, 0.58, 1)".
  std::string ToString() const;

 private:
  /// The bezier parameter s in [0, 1] whose x is `x` (Newton, bisection fallback).
  double SolveForX(double x) const;

  Kind kind_ = Kind::kLinear;
  double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;
};
std::ostream& operator<<(std::ostream& os, const Easing& easing);

}  // namespace omokage
