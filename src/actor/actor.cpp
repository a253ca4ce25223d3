#include "actor/actor.h"

namespace omokage {

int Actor::ExpressionIndex(const std::string& expression) const {
  for (size_t i = 0; i < expressions.size(); ++i) {
    if (expressions[i] == expression) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> FacePointsOf(const Actor& actor) {
  if (!actor.face_points.empty()) return actor.face_points;
  std::vector<bool> outline(static_cast<size_t>(actor.point_count), false);
  for (int i : actor.silhouettes.head) outline[static_cast<size_t>(i)] = true;
  for (int i : actor.silhouettes.body) outline[static_cast<size_t>(i)] = true;
  std::vector<int> face;
  for (int i = 0; i < actor.point_count; ++i) {
    if (!outline[static_cast<size_t>(i)]) face.push_back(i);
  }
  return face;
}

GeometryInput GeometryInputOf(const Actor& actor) {
  GeometryInput input;
  input.expressions = actor.expressions;
  input.stable = actor.stable;
  input.reference = actor.reference;
  input.silhouettes = actor.silhouettes;
  for (const ActorView& view : actor.views) {
    input.views.push_back(view.points);
    input.view_expression.push_back(view.expression);
  }
  return input;
}

}  // namespace omokage
