#include "geometry/input_checks.h"

#include <cmath>
#include <set>
#include <string>

#include "geometry/camera_fit.h"
#include "util/error.h"

namespace omokage {
namespace {

// Stable points closer than this (relative to the view's extent) in every view of an
// expression are the same 3D point: they add nothing and hide a marking mistake.
constexpr double kSamePlaceRelative = 1e-6;
// Below this flatness the reference points are treated as coplanar (see Flatness).
constexpr double kMinReferenceFlatness = 1e-2;

std::string Str(int i) { return std::to_string(i); }

void CheckViews(const GeometryInput& input) {
  if (input.expressions.empty() || input.views.empty()) {
    throw InputError("the actor has no views; list at least two photos per expression");
  }
  if (input.view_expression.size() != input.views.size()) {
    throw InputError("each view needs an expression (" + Str(input.views.size()) + " views, " +
                     Str(input.view_expression.size()) + " expressions given)");
  }
  const Eigen::Index points = input.views[0].rows();
  if (points < 4) {
    throw InputError("the views have " + Str(points) +
                     " feature points; at least 4 are needed (set 'points')");
  }
  for (size_t v = 0; v < input.views.size(); ++v) {
    const Eigen::MatrixX2d& view = input.views[v];
    if (view.rows() != points) {
      throw InputError("view " + Str(v) + " has " + Str(view.rows()) + " points but view 0 has " +
                       Str(points) + "; every photo needs the same points");
    }
    for (Eigen::Index i = 0; i < view.rows(); ++i) {
      if (!std::isfinite(view(i, 0)) || !std::isfinite(view(i, 1))) {
        throw InputError("view " + Str(v) + " has a NaN or infinite coordinate at point " + Str(i) +
                         "; every feature point must be marked in every photo");
      }
    }
    const int e = input.view_expression[v];
    if (e < 0 || e >= static_cast<int>(input.expressions.size())) {
      throw InputError("view " + Str(v) + " has expression id " + Str(e) + " but there are " +
                       Str(input.expressions.size()) + " expressions");
    }
  }
  for (size_t e = 0; e < input.expressions.size(); ++e) {
    int count = 0;
    for (int ve : input.view_expression) count += ve == static_cast<int>(e) ? 1 : 0;
    if (count < 2) {
      throw InputError("expression '" + input.expressions[e] + "' has " + Str(count) +
                       (count == 1 ? " view" : " views") +
                       "; every expression needs at least 2 views from different "
                       "directions: add another photo of it");
    }
  }
}

void CheckStable(const GeometryInput& input) {
  const int points = static_cast<int>(input.views[0].rows());
  const std::vector<int>& stable = input.stable;
  if (stable.size() < 4) {
    throw InputError("only " + Str(stable.size()) +
                     " stable (representative) points; at least 4, not coplanar in 3D, are "
                     "needed: list more in 'stable' (eye corners, nose tip, ear roots, chin)");
  }
  std::set<int> seen;
  for (int s : stable) {
    if (s < 0 || s >= points) {
      throw InputError("stable point " + Str(s) + " is out of range: the points are 0.." +
                       Str(points - 1));
    }
    if (!seen.insert(s).second) {
      throw InputError("stable point " + Str(s) + " is listed twice; list each point once");
    }
  }
  for (size_t a = 0; a < stable.size(); ++a) {
    for (size_t b = a + 1; b < stable.size(); ++b) {
      bool apart = false;
      for (const Eigen::MatrixX2d& view : input.views) {
        const double extent = (view.colwise().maxCoeff() - view.colwise().minCoeff()).norm();
        const double gap = (view.row(stable[a]) - view.row(stable[b])).norm();
        if (gap > kSamePlaceRelative * extent) apart = true;
      }
      if (!apart) {
        throw InputError("stable points " + Str(stable[a]) + " and " + Str(stable[b]) +
                         " are at the same place in every view (duplicated); list distinct "
                         "points in 'stable' or fix their coordinates");
      }
    }
  }
}

void CheckReference(const GeometryInput& input) {
  if (!input.reference) return;
  const Eigen::MatrixX3d& reference = *input.reference;
  if (reference.rows() != static_cast<Eigen::Index>(input.stable.size())) {
    throw InputError("the reference has " + Str(reference.rows()) + " points but 'stable' lists " +
                     Str(input.stable.size()) + "; give one 3D point per stable point");
  }
  if (!reference.allFinite()) {
    throw InputError("the reference has a NaN or infinite coordinate; give finite numbers");
  }
  if (Flatness(reference) < kMinReferenceFlatness) {
    throw InputError(
        "the reference points are (nearly) coplanar in 3D; the stable points need depth: add "
        "one off their plane (such as the nose tip) or fix the Z coordinates");
  }
}

void CheckSilhouettes(const GeometryInput& input) {
  const int points = static_cast<int>(input.views[0].rows());
  const std::set<int> stable(input.stable.begin(), input.stable.end());
  std::set<int> seen;
  for (const std::vector<int>* list : {&input.silhouettes.head, &input.silhouettes.body}) {
    for (int i : *list) {
      if (i < 0 || i >= points) {
        throw InputError("outline point " + Str(i) + " is out of range: the points are 0.." +
                         Str(points - 1));
      }
      if (stable.count(i)) {
        throw InputError("point " + Str(i) +
                         " is both an outline point and a stable point; an outline is "
                         "where the person's edge lies in each photo, not a fixed point: "
                         "list it in one of them only");
      }
      if (!seen.insert(i).second) {
        throw InputError("outline point " + Str(i) + " is listed twice; list each point once");
      }
    }
  }
  if (!seen.empty() && points - static_cast<int>(seen.size()) < 3) {
    throw InputError("all but " + Str(points - static_cast<int>(seen.size())) +
                     " points are outline points; the face needs at least 3 others");
  }
}

}  // namespace

void CheckGeometryInput(const GeometryInput& input) {
  CheckViews(input);
  CheckStable(input);
  CheckSilhouettes(input);
  CheckReference(input);
}

}  // namespace omokage
