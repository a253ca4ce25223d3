// Expression displacement fields of the synthetic head (model units). Each expression is
// a fixed combination of a few muscle-like basis fields; mixing expressions is linear in
// the displacements.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/gaze.h"

namespace omokage::synthetic {

/// The parts the head is made of; the order is the render order of parts() too.
enum class Part : unsigned char {
  kBackground = 0,
  kSkin,
  kEyeball,
  kMouth,  // the dark mouth interior
  kUpperTeeth,
  kLowerTeeth,
  kTongue,
  kEar,
  kNeck,
  kSocket,  // the dark flesh behind an eyeball
};

/// Expression names in their fixed order (index = expression id).
const std::vector<std::string>& ExpressionNames();

/// Displacement of a vertex of `part` in expression `expression` (index into
/// ExpressionNames()), before the stable-point mask is applied.
///   neutral  the vertex's neutral position, model units
///   design   for skin, the design coordinates of its parameters; else neutral.xy
Eigen::Vector3d ExpressionDisplacement(int expression, Part part, const Eigen::Vector3d& neutral,
                                       const Eigen::Vector2d& design);

/// Where the eyes look in a mix (#E weights): (yaw, pitch) in degrees relative to the
/// head, with the signs of the head's own angles (docs/contract.md, "Angles").
Eigen::Vector2d GazeDegrees(const Eigen::VectorXd& weights);
/// The rotation of an eyeball about its centre (head frame) that turns its gaze by
/// `degrees` (yaw, pitch).
Eigen::Matrix3d EyeRotation(const Eigen::Vector2d& degrees);
/// How shut the lids are in a mix (#E weights): 0 open .. 1 shut.
double LidClosure(const Eigen::VectorXd& weights);

/// Over how much distance (model units) beyond a stable point's own skin triangle an
/// expression's skin field fades in, so that the stable point itself never moves.
double StillFalloff(int expression);

}  // namespace omokage::synthetic
