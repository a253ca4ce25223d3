#include "render/frame_renderer.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "actor/actor_file.h"
#include "speech/nods.h"
#include "synthetic/synthetic_actor.h"
#include "util/image_file.h"

namespace omokage {
namespace {

const Actor& ActorOf(const Timeline& t, std::unique_ptr<const Actor>& loaded) {
  if (t.actor == "builtin:synthetic") return BuiltinSyntheticActor();
  if (t.actor.rfind("builtin:", 0) == 0) {
    throw InputError(t.actor_loc, "unknown built-in actor '" + t.actor +
                                      "'; the built-in one is builtin:synthetic");
  }
  std::error_code ec;
  if (!std::filesystem::exists(t.actor, ec)) {  // a manifest, or an actor folder
    throw InputError(t.actor_loc, "actor manifest " + t.actor +
                                      " does not exist; the path is relative to the timeline");
  }
  loaded = std::make_unique<const Actor>(LoadActor(ActorManifestPath(t.actor)));
  return *loaded;
}

cv::Mat LoadBackground(const Timeline& t) {
  if (t.background_image.empty()) return {};
  cv::Mat image = ReadImageFile(t.background_image);
  if (image.empty()) {
    throw InputError(t.background_image_loc, "cannot read the background image " +
                                                 t.background_image +
                                                 "; give a PNG or JPEG file (relative to the "
                                                 "timeline)");
  }
  cv::resize(image, image, cv::Size(t.video.width, t.video.height), 0, 0, cv::INTER_AREA);
  return image;
}

std::vector<std::pair<std::string, double>> Named(const Eigen::VectorXd& weights,
                                                  const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, double>> named;
  for (size_t i = 0; i < names.size(); ++i) {
    if (weights[static_cast<Eigen::Index>(i)] != 0) named.emplace_back(names[i], weights[i]);
  }
  return named;
}

}  // namespace

std::shared_ptr<const FaceEngine> LoadEngine(const Timeline& timeline) {
  // The engine refers to its actor, so the two live together.
  struct Loaded {
    std::unique_ptr<const Actor> actor;  // null for built-in actors
    std::unique_ptr<const FaceEngine> engine;
  };
  auto loaded = std::make_shared<Loaded>();
  loaded->engine = std::make_unique<const FaceEngine>(ActorOf(timeline, loaded->actor));
  return std::shared_ptr<const FaceEngine>(loaded, loaded->engine.get());
}

std::shared_ptr<const FaceEngine> EngineCache::For(const Timeline& timeline) {
  std::lock_guard lock(mutex_);
  std::shared_ptr<const FaceEngine>& engine = engines_[timeline.actor];
  if (!engine) engine = LoadEngine(timeline);
  return engine;
}

FrameRenderer::FrameRenderer(const Timeline& timeline)
    : FrameRenderer(timeline, LoadEngine(timeline)) {}

FrameRenderer::FrameRenderer(const Timeline& timeline, std::shared_ptr<const FaceEngine> engine)
    : timeline_(timeline),
      engine_(std::move(engine)),
      sampler_(timeline, engine_->actor().expressions),
      background_image_(LoadBackground(timeline)),
      framing_(VideoCallFraming(*engine_, cv::Size(timeline.video.width, timeline.video.height))) {
  if (!timeline.speech.empty()) {
    speech_ = SynthesizeSpeech(timeline.speech);
    if (timeline.idle.nods && timeline.idle.amount > 0) nods_ = StressedSyllables(*speech_);
  }
}

FrameState FrameRenderer::StateAt(int index) const {
  const double t = timeline_.FrameTime(index);
  FrameState state = sampler_.At(t);
  state.pose.pitch += NodPitchAt(nods_, t, timeline_.idle.amount);
  if (speech_) {
    // Speech takes the mouth over from the keyframed expression (speech_track.h).
    const auto& names = sampler_.expressions();
    const auto mixed =
        CombineWithSpeech(Named(state.expression_weights, names), MouthShapeAt(*speech_, t), names);
    state.expression_weights.setZero();
    for (const auto& [name, w] : mixed) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it != names.end()) state.expression_weights[it - names.begin()] += w;
    }
  }
  return state;
}

std::string GazeIgnoredWarning(const FrameRenderer& frames) {
  const auto& keys = frames.timeline().keyframes;
  const bool asks = std::any_of(keys.begin(), keys.end(), [](const Keyframe& k) {
    return k.gaze && (k.gaze->camera || !k.gaze->degrees.isZero());
  });
  return asks && !frames.engine().gaze_expressions().can_look() ? kNoGazeWarning : "";
}

FaceRequest FrameRenderer::RequestAt(int index, int threads) const {
  const FrameState s = StateAt(index);
  FaceRequest r;
  r.target = engine_->geometry().TargetFromPose(s.pose);
  r.expression_weights = s.expression_weights;
  r.blink = s.blink;
  r.gaze = s.gaze;
  if (s.texture_expression >= 0) {
    r.texture = TextureMode::kSingleExpression;
    r.texture_expression = s.texture_expression;
  }
  const int w = timeline_.video.width, h = timeline_.video.height;
  r.canvas = cv::Size(w, h);
  // Framing: at scale 1 and offset 0 the actor sits as in a video call (framing.h); the
  // scale zooms about the eyes' point and the offset moves it by output pixels.
  r.scale = framing_.scale * s.scale;
  r.offset = framing_.canvas_anchor + s.offset - r.scale * framing_.actor_anchor;
  // Nothing behind the person: black, which an output with alpha makes transparent.
  r.background.colour = timeline_.background_none
                            ? cv::Scalar(0, 0, 0)
                            : cv::Scalar(s.background[2], s.background[1], s.background[0]);
  r.background.image = background_image_;
  r.threads = std::max(1, threads);
  return r;
}

// At most this many frames are kept for reuse (more are only in flight when a caller
// keeps frames; those then get buffers of their own).
constexpr size_t kMaxPooledFrames = 16;

FrameRenderer::PooledFrame* FrameRenderer::TakeFrame(cv::Size size, cv::Mat& held) const {
  std::lock_guard lock(pool_mutex_);
  for (PooledFrame& frame : pool_) {
    // Only the pool's reference left: the caller it went to has let it go. (cv::Mat
    // changes the count atomically, so it is read so too.)
    if (CV_XADD(&frame.image.u->refcount, 0) == 1) {
      held = frame.image;
      return &frame;
    }
  }
  held.create(size, CV_8UC3);
  if (pool_.size() >= kMaxPooledFrames) return nullptr;
  PooledFrame& frame = pool_.emplace_back();
  frame.image = held;  // set before the lock goes: others then see it taken
  return &frame;
}

cv::Mat FrameRenderer::Render(int index, int threads) const {
  return Draw(index, threads, nullptr);
}

cv::Mat FrameRenderer::RenderMatted(int index, int threads, cv::Mat& matte) const {
  return Draw(index, threads, &matte);
}

cv::Mat FrameRenderer::Draw(int index, int threads, cv::Mat* matte) const {
  const FaceRequest request = RequestAt(index, threads);
  cv::Mat held;
  PooledFrame* frame = TakeFrame(request.canvas, held);
  // Only the holder of a frame touches its record until it lets the frame go.
  const bool shows_background =
      frame && frame->shows_background &&
      frame->background_image == request.background.image.data &&
      (request.background.image.data || frame->colour == request.background.colour);
  const cv::Rect stale = shows_background ? frame->face : cv::Rect(cv::Point(0, 0), held.size());
  if (frame) frame->shows_background = false;  // until drawn: an error may stop it half way
  const cv::Rect face = matte ? engine_->RenderMattedInto(request, stale, held, *matte)
                              : engine_->RenderInto(request, stale, held);
  if (frame) {
    frame->shows_background = true;
    frame->face = face;
    frame->colour = request.background.colour;
    frame->background_image = request.background.image.data;
  }
  return held;
}

}  // namespace omokage
