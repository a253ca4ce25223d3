// A timeline bound to its actor: the image of any frame. `render` and `still` both make
// their frames here, so a still is exactly the frame the video encodes.
#pragma once

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>

#include "engine/face_engine.h"
#include "render/framing.h"
#include "speech/speech_track.h"
#include "timeline/timeline.h"
#include "timeline/timeline_sampler.h"
#include "util/sound.h"

namespace omokage {

/// The engine of the actor `timeline` names, loaded (InputError at the timeline's
/// `actor:` when it cannot be).
std::shared_ptr<const FaceEngine> LoadEngine(const Timeline& timeline);

/// The engines of the actors a run's timelines name, each loaded once: a sweep's
/// variations share them instead of loading the actor again for every video.
/// Thread-safe.
class EngineCache {
 public:
  std::shared_ptr<const FaceEngine> For(const Timeline& timeline);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const FaceEngine>> engines_;  // by actor
};

class FrameRenderer;

/// The warning to give when the timeline's keyframes set a gaze that the actor cannot
/// show (it has no photos of its eyes turned), else empty.
std::string GazeIgnoredWarning(const FrameRenderer& frames);

class FrameRenderer {
 public:
  /// Loads what `timeline` names (actor, background image, speech) and checks it against
  /// the actor. InputError at the timeline's file:line:col on anything unusable.
  /// `timeline` must outlive this.
  explicit FrameRenderer(const Timeline& timeline);
  /// The same with the actor's engine already loaded (LoadEngine, EngineCache).
  FrameRenderer(const Timeline& timeline, std::shared_ptr<const FaceEngine> engine);

  const Timeline& timeline() const { return timeline_; }
  const TimelineSampler& sampler() const { return sampler_; }
  const FaceEngine& engine() const { return *engine_; }

  /// What frame `index` shows (its time is index / fps).
  FrameState StateAt(int index) const;
  /// The request for the engine at frame `index`; `threads` bands render in parallel
  /// (the image does not depend on it).
  FaceRequest RequestAt(int index, int threads) const;
  /// Frame `index`: CV_8UC3 BGR, video width by height. Read-only: once released, its
  /// buffer is reused for a later frame (only the face's rectangle is redrawn), which
  /// saves a frame's worth of fresh memory and background fill per frame.
  cv::Mat Render(int index, int threads) const;
  /// Frame `index` for an output with alpha (FaceEngine::RenderMattedInto): the colour,
  /// a pooled buffer as Render's, and the person's matte in `matte` (video sized CV_8U).
  /// With `background: none` the colour is black where the matte is 0.
  cv::Mat RenderMatted(int index, int threads, cv::Mat& matte) const;

  /// The timeline's speech (voice and phoneme timing), or null when it has none.
  const SpeechTrack* speech() const { return speech_ ? &*speech_ : nullptr; }
  /// The voice of the timeline's speech lines, or null when it has none.
  const Sound* audio() const { return speech_ ? &speech_->sound : nullptr; }

 private:
  const Timeline& timeline_;
  std::shared_ptr<const FaceEngine> engine_;
  TimelineSampler sampler_;
  cv::Mat background_image_;  // canvas sized, or empty
  Framing framing_;           // where scale 1, offset 0 puts the actor
  std::optional<SpeechTrack> speech_;

  // A buffer handed out before and what it shows: its background and, over it, a face
  // within `face`.
  struct PooledFrame {
    cv::Mat image;
    bool shows_background = false;  // false: not drawn yet
    cv::Rect face;
    cv::Scalar colour;
    const void* background_image = nullptr;  // data of the background image, if any
  };
  /// In `held`, a `size` buffer no one else holds: a pooled one let go by its last
  /// caller, or a new one (pooled while the pool has room: then the result is not
  /// null). `held` marks it taken until the caller lets it go.
  PooledFrame* TakeFrame(cv::Size size, cv::Mat& held) const;
  /// Render, and with `matte` RenderMatted.
  cv::Mat Draw(int index, int threads, cv::Mat* matte) const;
  mutable std::mutex pool_mutex_;
  mutable std::list<PooledFrame> pool_;  // stable addresses while it grows
};

}  // namespace omokage
