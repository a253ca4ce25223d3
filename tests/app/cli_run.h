// What the command-line tests share: the actor fixtures, the common runner
// (tests/common/run_omokage.h) and the `points` answer read back.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "../actor/exact_actor.h"
#include "../common/run_omokage.h"

namespace omokage::testing {

/// The numbers of a `points` JSON answer, as #P by 2; empty when it is not that shape.
inline Eigen::MatrixX2d PointsFromJson(const std::string& json) {
  const std::string head = "{\"points\": [";
  if (json.rfind(head, 0) != 0) return {};
  std::vector<double> values;
  const char* p = json.c_str() + head.size();
  while (*p) {
    if ((*p >= '0' && *p <= '9') || *p == '-') {
      char* end = nullptr;
      values.push_back(std::strtod(p, &end));
      p = end;
    } else {
      ++p;
    }
  }
  if (values.size() % 2) return {};
  Eigen::MatrixX2d points(values.size() / 2, 2);
  for (size_t i = 0; i < values.size(); ++i) points(i / 2, i % 2) = values[i];
  return points;
}

}  // namespace omokage::testing
