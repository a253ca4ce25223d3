#include "engine/face_engine.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "actor/actor_file.h"
#include "geometry/pose.h"
#include "texture/composite.h"
#include "texture/texture_weights.h"
#include "texture/warp.h"
#include "util/check.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr int kMaxCanvas = 16384;  // pixels per side, as --size accepts

TextureSource BuildTexture(const Actor& actor) {
  std::vector<cv::Mat> images;
  std::vector<Eigen::MatrixX2d> points;
  std::vector<int> expressions;  // photos of one expression are compared for foreshortening
  for (const ActorView& view : actor.views) {
    images.push_back(view.image);
    points.push_back(view.points);
    expressions.push_back(view.expression);
  }
  try {
    return TextureSource(images, points, actor.triangles, expressions);
  } catch (const InputError& e) {
    throw e.WithFileIfMissing(FileLoc{actor.manifest_file, 0, 0});
  }
}

cv::Size CanvasOf(const Actor& actor, const FaceRequest& request) {
  cv::Size canvas = request.canvas;
  if (canvas.empty()) canvas = actor.views.front().image.size();
  if (canvas.width < 1 || canvas.height < 1 || canvas.width > kMaxCanvas ||
      canvas.height > kMaxCanvas) {
    throw InputError("canvas " + std::to_string(canvas.width) + "x" +
                     std::to_string(canvas.height) + " is out of range; give 1.." +
                     std::to_string(kMaxCanvas) + " pixels per side");
  }
  return canvas;
}

cv::Mat BackgroundImage(const Background& background, cv::Size canvas) {
  cv::Mat image = background.image;
  if (image.type() == CV_8UC1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  if (image.type() == CV_8UC4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  if (image.type() != CV_8UC3) {
    throw InputError("the background image is not 8-bit; give an 8-bit colour or grey image");
  }
  if (image.size() == canvas) return image;
  cv::Mat resized;
  cv::resize(image, resized, canvas, 0, 0, cv::INTER_AREA);
  return resized;
}

// The photos' mattes as 3-channel pictures (a photo without one is the person all over);
// none when no photo has a matte.
std::optional<TextureSource> BuildMattes(const Actor& actor) {
  bool any = false;
  for (const ActorView& view : actor.views) any = any || !view.matte.empty();
  if (!any) return std::nullopt;
  std::vector<cv::Mat> mattes;
  std::vector<Eigen::MatrixX2d> points;
  std::vector<int> expressions;
  for (const ActorView& view : actor.views) {
    cv::Mat matte(view.image.size(), CV_8UC3, cv::Scalar::all(255));
    if (!view.matte.empty()) cv::cvtColor(view.matte, matte, cv::COLOR_GRAY2BGR);
    mattes.push_back(matte);
    points.push_back(view.points);
    expressions.push_back(view.expression);
  }
  return TextureSource(mattes, points, actor.triangles, expressions);
}

// Pixels of `layer` where the mattes, warped and blended as the photos were (`matte`),
// show less than half the person are not drawn: the photos' backgrounds inside the mesh
// (between the outline's points) are left out, and the seam antialiases the matte's edge.
void CutByMatte(const FaceLayer& matte, FaceLayer& layer) {
  OMOKAGE_CHECK(matte.roi == layer.roi, "the matte is warped where the face is");
  for (int y = 0; y < layer.roi.height; ++y) {
    const uint8_t* person = matte.colour.ptr<uint8_t>(y);
    uint8_t* cover = layer.coverage.ptr<uint8_t>(y);
    for (int x = 0; x < layer.roi.width; ++x) {
      if (cover[x] && person[4 * x] < 128) cover[x] = 0;
    }
  }
}

// Which triangles touch the person's outline (a vertex among the silhouette points).
std::vector<bool> SilhouetteTriangles(const Actor& actor) {
  std::vector<bool> outline(actor.point_count, false);
  for (int i : actor.silhouettes.head) outline[i] = true;
  for (int i : actor.silhouettes.body) outline[i] = true;
  std::vector<bool> touches;
  for (const Triangle& t : actor.triangles) {
    touches.push_back(outline[t[0]] || outline[t[1]] || outline[t[2]]);
  }
  return touches;
}

// Whether the warp draws triangle `t` at `points`: its output area has its front sign
// and is not degenerate (texture/warp.cpp culls the others).
bool IsDrawn(const Eigen::MatrixX2d& points, const Triangle& t, int front_sign) {
  const double a2 = SignedTriangleArea2(points, t);
  return std::abs(a2) > 1e-9 && (a2 > 0) == (front_sign > 0);
}

// A triangle the frame draws, with its bounding box in output pixels.
struct DrawnTriangle {
  size_t index;
  double x0, y0, x1, y1;
};

// Whether a drawn triangle that point `i` is not a corner of covers it and is nearer
// there: the warp's per-pixel depth test (the depth interpolated across the triangle,
// the nearest surface wins; docs/method.md) at the point's own position. Depths within
// kDepthTolerance of the point's count as its own surface, so a fold of the mesh onto
// itself does not hide its points.
bool CoveredByNearer(const Eigen::MatrixX2d& points, const Eigen::VectorXd& depth,
                     const TriangleMesh& mesh, const std::vector<DrawnTriangle>& drawn, int i) {
  constexpr double kDepthTolerance = 1e-6;  // actor pixels
  const Eigen::Vector2d p = points.row(i);
  for (const DrawnTriangle& drawn_triangle : drawn) {
    if (p.x() < drawn_triangle.x0 || p.x() > drawn_triangle.x1 || p.y() < drawn_triangle.y0 ||
        p.y() > drawn_triangle.y1) {
      continue;  // most triangles: this test alone (a frame's data tests every pair)
    }
    const Triangle& tri = mesh[drawn_triangle.index];
    if (tri[0] == i || tri[1] == i || tri[2] == i) continue;
    const Eigen::Vector2d a = points.row(tri[0]), b = points.row(tri[1]), c = points.row(tri[2]);
    const Eigen::Vector2d e1 = b - a, e2 = c - a, d = p - a;
    const double det = e1.x() * e2.y() - e2.x() * e1.y();
    const double u = (d.x() * e2.y() - e2.x() * d.y()) / det;
    const double v = (e1.x() * d.y() - d.x() * e1.y()) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const double z = (1 - u - v) * depth[tri[0]] + u * depth[tri[1]] + v * depth[tri[2]];
    if (z < depth[i] - kDepthTolerance) return true;
  }
  return false;
}

}  // namespace

FaceEngine::FaceEngine(const Actor& actor)
    : actor_(WithBlinkPhotos(actor)),
      geometry_(BuildFaceGeometry(actor_)),
      texture_(BuildTexture(actor_)),
      eyelids_(EyelidsOf(actor_)),
      gaze_expressions_(GazeExpressionsOf(actor_)),
      silhouette_triangles_(SilhouetteTriangles(actor_)),
      mattes_(BuildMattes(actor_)) {}

Eigen::VectorXd FaceEngine::GeometryWeights(const FaceRequest& request) const {
  if (!(request.blink >= 0 && request.blink <= 1)) {
    throw InputError("blink must lie in 0..1 (0 open, 1 closed)");
  }
  CheckGaze(request.gaze);
  if (request.expression_weights.size() != geometry_.expression_count()) {
    return request.expression_weights;  // Synthesize and TextureWeights say what is wrong
  }
  return BlinkGeometryWeights(
      eyelids_, GazeGeometryWeights(gaze_expressions_, request.expression_weights, request.gaze),
      request.blink);
}

Eigen::MatrixX2d FaceEngine::Points(const FaceRequest& request) const {
  if (!(std::isfinite(request.scale) && request.scale > 0 && request.scale < 1e4) ||
      !request.offset.allFinite()) {
    throw InputError(
        "the framing scale must be a positive number below 10000 and the offset "
        "finite");
  }
  const Eigen::MatrixX2d actor_points =
      geometry_.Synthesize(request.target, GeometryWeights(request));
  Eigen::MatrixX2d out = request.scale * actor_points;
  out.rowwise() += request.offset.transpose();
  return out;
}

std::vector<bool> FaceEngine::PointsDrawn(const Eigen::MatrixX2d& points) const {
  const TriangleMesh& mesh = texture_.mesh();
  std::vector<bool> drawn(points.rows(), false);
  for (size_t t = 0; t < mesh.size(); ++t) {
    if (!IsDrawn(points, mesh[t], texture_.front_sign(int(t)))) continue;
    for (int i : mesh[t]) drawn[i] = true;
  }
  return drawn;
}

std::vector<bool> FaceEngine::PointsShown(const FaceRequest& request,
                                          const Eigen::MatrixX2d& points) const {
  const cv::Size canvas = CanvasOf(actor_, request);
  const TriangleMesh& mesh = texture_.mesh();
  const Eigen::VectorXd depth = geometry_.RoughDepth(request.target);
  std::vector<bool> on_mesh(points.rows(), false);
  std::vector<DrawnTriangle> drawn_triangles;
  for (size_t t = 0; t < mesh.size(); ++t) {
    for (int i : mesh[t]) on_mesh[i] = true;
    if (!IsDrawn(points, mesh[t], texture_.front_sign(int(t)))) continue;
    const Eigen::Vector2d a = points.row(mesh[t][0]), b = points.row(mesh[t][1]),
                          c = points.row(mesh[t][2]);
    drawn_triangles.push_back({t, std::min({a.x(), b.x(), c.x()}), std::min({a.y(), b.y(), c.y()}),
                               std::max({a.x(), b.x(), c.x()}), std::max({a.y(), b.y(), c.y()})});
  }
  const std::vector<bool> drawn = PointsDrawn(points);
  std::vector<bool> shown(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double x = points(i, 0), y = points(i, 1);
    const bool inside = x >= 0 && y >= 0 && x < canvas.width && y < canvas.height;
    shown[i] = inside && (drawn[i] || !on_mesh[i]) &&
               !CoveredByNearer(points, depth, mesh, drawn_triangles, static_cast<int>(i));
  }
  return shown;
}

Eigen::VectorXd FaceEngine::TextureWeights(const FaceRequest& request) const {
  return TextureWeightsAt(request, geometry_.TargetRotation(request.target));
}

Eigen::VectorXd FaceEngine::SilhouetteTextureWeights(const FaceRequest& request) const {
  return TextureWeightsAt(request, geometry_.SilhouetteRotation(request.target));
}

Eigen::VectorXd FaceEngine::TextureWeightsAt(const FaceRequest& request,
                                             const Eigen::Matrix3d& target) const {
  const int expressions = geometry_.expression_count();
  if (request.expression_weights.size() != expressions) {
    throw InputError("expected " + std::to_string(expressions) + " expression weights, got " +
                     std::to_string(request.expression_weights.size()));
  }
  const auto& rotations = geometry_.view_rotations();
  Eigen::VectorXd angles(static_cast<Eigen::Index>(rotations.size()));
  for (size_t i = 0; i < rotations.size(); ++i) {
    angles[i] = ViewingAngleDegrees(rotations[i], target);
  }
  // The lids close over the turned eyes: the blink photos are mixed in last.
  Eigen::VectorXd b = BlinkTextureWeights(
      eyelids_, GazeTextureWeights(gaze_expressions_, request.expression_weights, request.gaze),
      std::clamp(request.blink, 0.0, 1.0));
  const double sum = b.sum();
  if (std::abs(sum) > 1e-12) b /= sum;  // negative totals flip to the intended signs
  if (request.texture == TextureMode::kSingleExpression) {
    if (request.texture_expression < 0 || request.texture_expression >= expressions) {
      throw InputError("texture expression " + std::to_string(request.texture_expression) +
                       " does not exist; the actor has " + std::to_string(expressions));
    }
    b = Eigen::VectorXd::Unit(expressions, request.texture_expression);
  }
  std::vector<int> view_expression;
  for (const ActorView& view : actor_.views) view_expression.push_back(view.expression);
  const Eigen::VectorXd blend = BlendWeights(angles, view_expression, b);
  return request.texture == TextureMode::kNearest ? NearestWeights(blend) : blend;
}

const FaceLayer& FaceEngine::DrawLayer(const FaceRequest& request, cv::Size size) const {
  WarpRequest warp;
  warp.points = Points(request);
  warp.weights = TextureWeights(request);
  if (!actor_.silhouettes.empty()) {
    const Eigen::VectorXd silhouette = SilhouetteTextureWeights(request);
    if (silhouette != warp.weights) {
      warp.silhouette_triangles = silhouette_triangles_;
      warp.silhouette_weights = silhouette;
    }
  }
  warp.depth = geometry_.RoughDepth(request.target);
  warp.canvas = size;
  warp.threads = request.threads;
  warp.match_colours = request.match_colours;
  thread_local FaceLayer layer;  // reused: its buffers are as large as a face gets
  WarpFace(texture_, warp, layer);
  if (mattes_) {
    warp.match_colours = false;  // a matte is not a colour
    thread_local FaceLayer matte;
    WarpFace(*mattes_, warp, matte);
    CutByMatte(matte, layer);
  }
  return layer;
}

cv::Rect FaceEngine::Draw(const FaceRequest& request, const cv::Rect& stale, cv::Mat& canvas,
                          cv::Mat* matte) const {
  const cv::Size size = CanvasOf(actor_, request);
  cv::Rect redraw = stale;
  if (canvas.size() != size || canvas.type() != CV_8UC3) {
    canvas.create(size, CV_8UC3);
    redraw = cv::Rect(cv::Point(0, 0), size);
  }
  Background backdrop{request.background.colour, cv::Mat()};
  if (!request.background.image.empty()) {
    backdrop.image = BackgroundImage(request.background, size);
  }
  const FaceLayer& layer = DrawLayer(request, size);
  if (!matte) {
    CompositeFrame(layer, backdrop, request.feather, redraw, canvas, request.threads);
    return layer.roi;
  }
  // Straight alpha: the face's own colours wherever it is drawn (no seam: feather 0 is
  // the hard edge of the coverage), its opacity in the matte.
  CompositeFrame(layer, backdrop, 0, redraw, canvas, request.threads);
  matte->create(size, CV_8U);
  matte->setTo(0);
  if (layer.roi.area() > 0) {
    thread_local cv::Mat alpha;
    FaceAlpha(layer, request.feather, alpha);
    alpha.convertTo((*matte)(layer.roi), CV_8U, 255);  // rounded to the nearest
  }
  return layer.roi;
}

cv::Rect FaceEngine::RenderInto(const FaceRequest& request, const cv::Rect& stale,
                                cv::Mat& canvas) const {
  return Draw(request, stale, canvas, nullptr);
}

cv::Rect FaceEngine::RenderMattedInto(const FaceRequest& request, const cv::Rect& stale,
                                      cv::Mat& canvas, cv::Mat& matte) const {
  return Draw(request, stale, canvas, &matte);
}

MattedFace FaceEngine::RenderMatted(const FaceRequest& request) const {
  MattedFace face;
  RenderMattedInto(request, cv::Rect(), face.colour, face.matte);
  return face;
}

cv::Mat FaceEngine::Render(const FaceRequest& request) const {
  cv::Mat canvas;
  RenderInto(request, cv::Rect(), canvas);
  return canvas;
}

}  // namespace omokage
