// Which photos texture an output triangle, and with what shares: the per-triangle part
// of the blend weights (method §3.2), for the warp.
// Internal to src/texture.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "texture/texture_source.h"

namespace omokage {

/// Per-triangle scratch space of ChooseContributions: per group, the weight of its photos
/// that see the triangle, before and after foreshortening.
struct GroupSums {
  std::vector<double> before, after;
};

/// A photo that shows a triangle at less than this share of the output's size for it (both
/// for their scale, TextureSource::NormalisedArea) has collapsed it and cannot texture it.
inline constexpr double kCollapsedArea = 0.1;

/// The photos that texture triangle t as (photo, share) with the shares summing to 1: the
/// weighted photos that see it from the front, each weight scaled by how squarely the
/// photo sees it (ForeshorteningWeight), then the photos of each group (expression)
/// rescaled to keep the group's total, so that foreshortening moves weight between the
/// photos of an expression, not between expressions. A photo that has collapsed it
/// (kCollapsedArea: a shut mouth's lip band where the output's mouth is open, or a
/// surface nearly edge-on) does not count, and its weight goes to all the others. When no weighted
/// photo sees it, the photo that shows it largest for its scale; none when no photo sees it. At
/// most span::kMaxSamplers, the largest.
///   weights      #V, >= 0
///   output_area  the triangle's area in the output over the output's scale² (the summed
///                area of the triangles it shows)
void ChooseContributions(const TextureSource& source, const Eigen::VectorXd& weights, int t,
                         double output_area, GroupSums& groups,
                         std::vector<std::pair<int, double>>& chosen);

/// The shares as integers out of 1 << span::kWeightBits that sum to exactly that (so a
/// flat colour stays flat); shares that round to nothing are dropped from `chosen` too.
/// One photo left: it has the whole.
void QuantiseShares(std::vector<std::pair<int, double>>& chosen, std::vector<int16_t>& shares);

}  // namespace omokage
