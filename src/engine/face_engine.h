// The engine: an actor's geometry (method §2) and texture (method §3) together. One
// request in, one synthesized face (over a background) out.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "actor/actor.h"
#include "engine/eyelids.h"
#include "engine/gaze.h"
#include "geometry/face_geometry.h"
#include "texture/composite.h"
#include "texture/texture_source.h"

namespace omokage {

struct FaceLayer;

/// Where the output's texture comes from (the paper's Fig. 5 compares them).
enum class TextureMode {
  kBlend,             ///< weighted average of every photo (method §3.2)
  kNearest,           ///< only the single highest-weight photo
  kSingleExpression,  ///< only the photos of FaceRequest::texture_expression
};

/// One face to synthesize.
struct FaceRequest {
  StableTarget target;                 ///< from FaceGeometry::TargetFromPose / TargetFromSample
  Eigen::VectorXd expression_weights;  ///< #E, geometry weights (normalised by the engine)
  /// The eyelids, 0 open .. 1 closed, on top of the expression (engine/eyelids.h).
  double blink = 0;
  /// Where the eyes look relative to the head, (yaw, pitch) degrees (engine/gaze.h);
  /// ignored by an actor without photos of its eyes turned.
  Eigen::Vector2d gaze = Eigen::Vector2d::Zero();
  TextureMode texture = TextureMode::kBlend;
  int texture_expression = -1;  ///< expression id, for kSingleExpression
  cv::Size canvas;              ///< empty = the size of the actor's first photo
  /// outputFromActor: p_out = scale * p_actor + offset (framing), pixels.
  double scale = 1;
  Eigen::Vector2d offset{0, 0};
  Background background;
  double feather = 1;  ///< width of the seam between face and background, output pixels:
                       ///< one pixel antialiases the outline, as a camera would
  int threads = 1;     ///< row bands rendered in parallel
  /// Exposure and white balance of the photos matched before they are blended
  /// (WarpRequest::match_colours); off shows the photos' own colours side by side.
  bool match_colours = true;
};

/// A face for an output with alpha, as straight (not premultiplied) alpha.
struct MattedFace {
  cv::Mat colour;  ///< CV_8UC3 BGR
  cv::Mat matte;   ///< CV_8U, the person's opacity 0..255
};

class FaceEngine {
 public:
  /// Builds the actor's FaceGeometry. Geometry errors are InputErrors located at the
  /// actor's manifest (when it has one). An actor without photos of its eyes closed gets
  /// them made (WithBlinkPhotos), so actor() may have a `blink` expression more.
  explicit FaceEngine(const Actor& actor);

  const Actor& actor() const { return actor_; }
  const FaceGeometry& geometry() const { return geometry_; }

  /// The synthesized face over the background: CV_8UC3 BGR, request.canvas sized.
  /// Thread-safe (const). InputError on a request the engine cannot use (wrong weight
  /// count, unknown texture expression, absurd canvas or scale).
  cv::Mat Render(const FaceRequest& request) const;

  /// The synthesized face over the request's background, drawn into `canvas`, which is
  /// (re)made request.canvas sized CV_8UC3 when it is not (then it is drawn whole).
  /// Otherwise it must show that background everywhere but perhaps within `stale`: the
  /// rectangle this returned for the frame drawn into it before (so a reused canvas is
  /// written only there and where the face is now), or the whole canvas when it holds
  /// anything else. Returns the rectangle of the canvas the face may cover.
  cv::Rect RenderInto(const FaceRequest& request, const cv::Rect& stale, cv::Mat& canvas) const;

  /// RenderInto for an output with an alpha channel: `canvas` gets the face's own colours
  /// wherever a triangle is drawn (unblended at the seam) and the background elsewhere;
  /// `matte` is made canvas-sized CV_8U and gets the person's opacity, round(255 ×
  /// FaceAlpha): the feathered seam RenderInto blends with, 0 where no face is drawn.
  /// So canvas blended over a background by matte / 255 is what RenderInto draws over
  /// it, to within 1. Only this computes the matte: RenderInto stays as fast as ever.
  cv::Rect RenderMattedInto(const FaceRequest& request, const cv::Rect& stale, cv::Mat& canvas,
                            cv::Mat& matte) const;
  MattedFace RenderMatted(const FaceRequest& request) const;

  /// The synthesized feature points in the output frame: #P by 2, pixels.
  Eigen::MatrixX2d Points(const FaceRequest& request) const;

  /// Which of `points` (#P by 2, output pixels, as Points(request) gives them) the frame
  /// shows: inside the canvas, a vertex of a triangle that faces the camera there (the
  /// triangles drawn; a point only on turned-away triangles is hidden), and not covered
  /// by a nearer drawn triangle (the warp's depth test at the point: the far cheek behind
  /// the nose is hidden). A point in no triangle counts as shown when it is inside the
  /// canvas.
  std::vector<bool> PointsShown(const FaceRequest& request, const Eigen::MatrixX2d& points) const;

  /// Which of `points` are a vertex of a triangle the frame draws (one facing the
  /// camera), inside the canvas or not and whether or not a nearer part covers them:
  /// the extent of the person as drawn.
  std::vector<bool> PointsDrawn(const Eigen::MatrixX2d& points) const;

  /// How the actor closes its eyes (engine/eyelids.h).
  const Eyelids& eyelids() const { return eyelids_; }
  /// The photos of the eyes turned, where the actor has them (engine/gaze.h).
  const GazeExpressions& gaze_expressions() const { return gaze_expressions_; }
  /// The expression weights the geometry is made with: the request's with its gaze and
  /// blink.
  Eigen::VectorXd GeometryWeights(const FaceRequest& request) const;

  /// The texture weight of every photo for a request (#V, sums to 1), before per-triangle
  /// visibility; exposed for tests and diagnostics.
  Eigen::VectorXd TextureWeights(const FaceRequest& request) const;
  /// The same for the triangles of the person's outline, drawn from the nearest
  /// direction the photos cover (FaceGeometry::SilhouetteRotation).
  Eigen::VectorXd SilhouetteTextureWeights(const FaceRequest& request) const;

 private:
  /// The face layer of `request` on a `size` canvas (a per-thread buffer, valid until
  /// this thread draws again).
  const FaceLayer& DrawLayer(const FaceRequest& request, cv::Size size) const;
  /// TextureWeights for a head whose cameraFromHead is `rotation`.
  Eigen::VectorXd TextureWeightsAt(const FaceRequest& request,
                                   const Eigen::Matrix3d& rotation) const;
  /// RenderInto, and with `matte` RenderMattedInto.
  cv::Rect Draw(const FaceRequest& request, const cv::Rect& stale, cv::Mat& canvas,
                cv::Mat* matte) const;

  Actor actor_;
  FaceGeometry geometry_;
  TextureSource texture_;
  Eyelids eyelids_;
  GazeExpressions gaze_expressions_;
  std::vector<bool> silhouette_triangles_;  // per triangle: a vertex on the outline
  /// The photos' mattes as texture (white on the person), when any photo has one: warped
  /// like the photos, they cut the photos' backgrounds out of the face layer.
  std::optional<TextureSource> mattes_;
};

}  // namespace omokage
