#include "actor/actor.h"

namespace omokage {

int Actor::ExpressionIndex(const std::string& expression) const {
  for (size_t i = 0; i < expressions.size(); ++i) {
    if (expressions[i] == expression) return static_cast<int>(i);
  }
  return -1;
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
