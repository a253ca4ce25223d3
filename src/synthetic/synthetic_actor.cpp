#include "synthetic/synthetic_actor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "synthetic/head_expressions.h"
#include "synthetic/head_model.h"
#include "synthetic/head_render.h"
#include "synthetic/photo_cache.h"
#include "util/did_you_mean.h"
#include "util/error.h"
#include "util/parallel_for.h"

namespace omokage {
namespace {

int ExpressionIndexOf(const std::string& name) {
  const std::vector<std::string>& names = synthetic::ExpressionNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw InputError("the synthetic actor has no expression '" + name + "'" +
                     DidYouMeanHint(name, names) + " (use one of: " + JoinedList(names) + ")");
  }
  return static_cast<int>(it - names.begin());
}

// Expression weights (#E, summing to 1) of a mix; empty = neutral.
Eigen::VectorXd WeightsOf(const ExpressionMix& mix) {
  Eigen::VectorXd w =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(synthetic::ExpressionNames().size()));
  if (mix.empty()) w[0] = 1;
  for (const auto& [name, weight] : mix) {
    if (!std::isfinite(weight)) {
      throw InputError("the weight of expression '" + name + "' must be a finite number");
    }
    w[ExpressionIndexOf(name)] += weight;
  }
  if (std::abs(w.sum()) < 1e-9) {
    throw InputError(
        "the expression weights sum to zero; give weights with a positive sum, e.g. neutral=1");
  }
  return w / w.sum();
}

void CheckPose(const Pose& pose) {
  if (!std::isfinite(pose.yaw) || !std::isfinite(pose.pitch) || !std::isfinite(pose.roll)) {
    throw InputError("the pose angles must be finite numbers (degrees)");
  }
}

void CheckSize(int size) {
  if (size < 16 || size > 4096) {
    throw InputError("image size " + std::to_string(size) +
                     " is out of range; give a size from 16 to 4096 pixels");
  }
}

// The name a photo is labelled with: its largest-weight expression.
std::string LabelOf(const SyntheticView& view) {
  if (view.expression.empty()) return synthetic::ExpressionNames()[0];
  return std::max_element(view.expression.begin(), view.expression.end(),
                          [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

double ParseAngle(const std::string& text, const std::string& item) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw InputError(
        "--views: '" + text + "' in '" + item +
        "' is not a number; write NAME:YAW:PITCH[:ROLL] in degrees, e.g. neutral:-30:5");
  }
  return v;
}

// The cache key of a photo: its size, exact angles and exact weights.
std::string PhotoKey(const SyntheticView& view, int size) {
  std::string key = std::to_string(size);
  char number[40];
  for (double angle : {view.pose.yaw, view.pose.pitch, view.pose.roll}) {
    std::snprintf(number, sizeof number, "_%a", angle);
    key += number;
  }
  for (const auto& [name, weight] : view.expression) {
    std::snprintf(number, sizeof number, "=%a", weight);
    key += "_" + name + number;
  }
  return key;
}

cv::Mat PhotoOf(const SyntheticView& view, int size) {
  cv::Mat image = synthetic::CachedPhoto(
      PhotoKey(view, size), [&] { return RenderTrueView(view.pose, view.expression, size).image; });
  if (image.size() != cv::Size(size, size)) {  // a foreign file in the cache
    image = RenderTrueView(view.pose, view.expression, size).image;
  }
  return image;
}

Eigen::MatrixX2d PointsOf(const SyntheticView& view, int size) {
  const auto compute = [&] {
    return std::vector<Eigen::MatrixXd>{
        synthetic::HeadViewPoints(view.pose, WeightsOf(view.expression), size)};
  };
  std::vector<Eigen::MatrixXd> points = synthetic::CachedMatrices(PhotoKey(view, size), compute);
  if (points.size() != 1 || points[0].cols() != 2) points = compute();  // a foreign file
  return points[0];
}

// What every photo shares: the point count, the mesh, the stable points and their 3D
// reference. Cached like the photos, so that a cached actor needs no head model.
struct ActorFrame {
  int point_count = 0;
  TriangleMesh mesh;
  std::vector<int> stable;
  Eigen::MatrixX3d reference;
};

std::vector<Eigen::MatrixXd> FrameMatrices(int size) {
  const synthetic::HeadModel& head = synthetic::Head();
  Eigen::MatrixXd mesh(head.mesh.size(), 3);
  for (size_t t = 0; t < head.mesh.size(); ++t) {
    for (int k = 0; k < 3; ++k) mesh(static_cast<Eigen::Index>(t), k) = head.mesh[t][k];
  }
  Eigen::MatrixXd stable(head.stable.size(), 1);
  const Eigen::MatrixX3d neutral = synthetic::HeadFeaturePoints(WeightsOf({}), size);
  Eigen::MatrixXd reference(head.stable.size(), 3);
  for (size_t k = 0; k < head.stable.size(); ++k) {
    stable(static_cast<Eigen::Index>(k), 0) = head.stable[k];
    reference.row(static_cast<Eigen::Index>(k)) = neutral.row(head.stable[k]);
  }
  Eigen::MatrixXd count(1, 1);
  count(0, 0) = static_cast<double>(head.features.size());
  return {count, mesh, stable, reference};
}

ActorFrame FrameOf(int size) {
  std::vector<Eigen::MatrixXd> m = synthetic::CachedMatrices("frame-" + std::to_string(size),
                                                             [&] { return FrameMatrices(size); });
  if (m.size() != 4 || m[0].size() != 1 || m[1].cols() != 3 || m[2].cols() != 1 ||
      m[3].cols() != 3 || m[3].rows() != m[2].rows()) {
    m = FrameMatrices(size);  // a foreign file
  }
  ActorFrame frame;
  frame.point_count = static_cast<int>(m[0](0, 0));
  for (Eigen::Index t = 0; t < m[1].rows(); ++t) {
    frame.mesh.push_back(
        {static_cast<int>(m[1](t, 0)), static_cast<int>(m[1](t, 1)), static_cast<int>(m[1](t, 2))});
  }
  for (Eigen::Index k = 0; k < m[2].rows(); ++k)
    frame.stable.push_back(static_cast<int>(m[2](k, 0)));
  frame.reference = m[3];
  return frame;
}

}  // namespace

std::vector<std::string> SyntheticExpressionNames() { return synthetic::ExpressionNames(); }

std::vector<SyntheticView> DefaultSyntheticViews() {
  std::vector<SyntheticView> views;
  for (const std::string& name : synthetic::ExpressionNames()) {
    views.push_back({Pose{-30, 5, 0}, {{name, 1.0}}});
    views.push_back({Pose{30, -5, 0}, {{name, 1.0}}});
    if (views.size() == 2) {
      // Neutral also straight ahead with the head tipped forward and back: they show the
      // shoulders (in the frame only when the head tips forward) and under the chin, which
      // the side photos show edge-on or not at all.
      views.push_back({Pose{0, -25, 0}, {{name, 1.0}}});
      views.push_back({Pose{0, 25, 0}, {{name, 1.0}}});
    }
    // The eyes turned also straight ahead: from the side, the far eye's iris and white
    // are foreshortened, and a gaze is mostly looked at from the front.
    if (name.rfind("eyes_", 0) == 0) views.push_back({Pose{0, 0, 0}, {{name, 1.0}}});
  }
  return views;
}

std::vector<SyntheticView> ParseSyntheticViews(const std::string& list) {
  std::vector<SyntheticView> views;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    std::vector<std::string> fields;
    for (size_t p = 0; p <= item.size();) {
      const size_t colon = std::min(item.find(':', p), item.size());
      fields.push_back(item.substr(p, colon - p));
      p = colon + 1;
    }
    if (fields.size() < 3 || fields.size() > 4 || fields[0].empty()) {
      throw InputError("--views: '" + item +
                       "' is not NAME:YAW:PITCH[:ROLL]; e.g. --views neutral:-30:5,neutral:30:-5");
    }
    ExpressionIndexOf(fields[0]);
    SyntheticView view;
    view.pose.yaw = ParseAngle(fields[1], item);
    view.pose.pitch = ParseAngle(fields[2], item);
    if (fields.size() == 4) view.pose.roll = ParseAngle(fields[3], item);
    view.expression = {{fields[0], 1.0}};
    views.push_back(view);
    start = comma + 1;
  }
  return views;
}

TrueView RenderTrueView(const Pose& pose, const ExpressionMix& expression, int size) {
  CheckSize(size);
  CheckPose(pose);
  synthetic::HeadRender r = synthetic::RenderHead(pose, WeightsOf(expression), {size, 3, false});
  return TrueView{r.image, r.points, r.mask, r.face};
}

std::vector<bool> TrueVisiblePoints(const Pose& pose, const ExpressionMix& expression, int size) {
  CheckSize(size);
  CheckPose(pose);
  return synthetic::RenderHead(pose, WeightsOf(expression), {size, 3, true}).visible;
}

cv::Mat TrueBackground(int size) {
  CheckSize(size);
  return synthetic::BackgroundImage(size);
}

Eigen::MatrixX3d SyntheticFeaturePoints3d(const ExpressionMix& expression, int size) {
  CheckSize(size);
  return synthetic::HeadFeaturePoints(WeightsOf(expression), size);
}

Actor MakeSyntheticActor(const SyntheticActorOptions& options) {
  CheckSize(options.size);
  std::vector<SyntheticView> views =
      options.views.empty() ? DefaultSyntheticViews() : options.views;
  // Neutral first, then the other expressions in their fixed order; stable within each.
  std::stable_sort(views.begin(), views.end(), [](const auto& a, const auto& b) {
    return ExpressionIndexOf(LabelOf(a)) < ExpressionIndexOf(LabelOf(b));
  });
  for (const SyntheticView& v : views) {
    CheckPose(v.pose);
    WeightsOf(v.expression);
  }
  ActorFrame frame = FrameOf(options.size);
  Actor actor;
  actor.name = "synthetic";
  actor.point_count = frame.point_count;
  actor.triangles = std::move(frame.mesh);
  actor.stable = std::move(frame.stable);
  for (int i = 0; i < synthetic::kFacePoints; ++i) actor.face_points.push_back(i);
  actor.reference = frame.reference;
  std::vector<int> counts;
  actor.views.resize(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    const std::string label = LabelOf(views[i]);
    int e = actor.ExpressionIndex(label);
    if (e < 0) {
      actor.expressions.push_back(label);
      counts.push_back(0);
      e = static_cast<int>(actor.expressions.size()) - 1;
    }
    char stem[96];
    std::snprintf(stem, sizeof stem, "%s-%d", label.c_str(), counts[e]++);
    actor.views[i].image_file = std::string(stem) + ".png";
    actor.views[i].points_file = std::string(stem) + ".pts";
    actor.views[i].expression = e;
  }
  // Photos are independent renders: spread them over the cores.
  ParallelFor(views.size(), [&](size_t i) {
    actor.views[i].image = PhotoOf(views[i], options.size);
    actor.views[i].points = PointsOf(views[i], options.size);
  });
  return actor;
}

const Actor& BuiltinSyntheticActor() {
  static const Actor actor = MakeSyntheticActor();
  return actor;
}

}  // namespace omokage
