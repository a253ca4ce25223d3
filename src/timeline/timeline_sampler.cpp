#include "timeline/timeline_sampler.h"

#include <algorithm>
#include <optional>
#include <string>

#include "engine/gaze.h"
#include "util/did_you_mean.h"

namespace omokage {
namespace {

const Eigen::Vector3d kDefaultBackground(32, 32, 36);

template <typename T, typename Get>
Track BuildTrack(const Timeline& t, bool smooth, Get get) {
  std::vector<TrackKey> keys;
  for (const Keyframe& k : t.keyframes) {
    std::optional<T> v = get(k);
    if (!v) continue;
    Eigen::VectorXd value;
    if constexpr (std::is_same_v<T, double>) {
      value = Eigen::VectorXd::Constant(1, *v);
    } else {
      value = *v;
    }
    keys.push_back({k.time, value, k.ease});
  }
  return Track(std::move(keys), smooth);
}

// The framing scale between the keyframes that set it must stay a usable size (the
// engine takes 0 < scale < 10000): a cubic-bezier whose y control points lie far beyond
// 0..1 can carry it below zero or past that. Sampled, as a frame would be, 256 times a
// segment; the error names the keyframe whose easing does it.
void CheckScaleStaysUsable(const Timeline& t, const Track& scale) {
  const Keyframe* from = nullptr;
  for (const Keyframe& k : t.keyframes) {
    if (!k.scale) continue;
    for (int i = 1; from && i < 256; ++i) {
      const double time = from->time + (k.time - from->time) * i / 256.0;
      const double value = scale.At(time)[0];
      if (!(value > 0 && value < 10000)) {
        throw InputError(from->loc, "this keyframe's easing carries the framing scale to " +
                                        std::to_string(value) + " at " + std::to_string(time) +
                                        " s; it must stay above 0 and below 10000: give a "
                                        "gentler easing");
      }
    }
    from = &k;
  }
}

Eigen::VectorXd ValueOr(const Track& track, double seconds, const Eigen::VectorXd& fallback) {
  return track.empty() ? fallback : track.At(seconds);
}

// Idle motion on top of the keyframed pose and framing. Not added at all when off, so
// amount 0 gives the keyframes' values bit for bit.
void AddIdleMotion(const IdleOffset& idle, int frame_height, FrameState& s) {
  s.pose.yaw += idle.yaw;
  s.pose.pitch += idle.pitch;
  s.pose.roll += idle.roll;
  s.offset.y() -= idle.rise * frame_height;  // output y points down
}

}  // namespace

TimelineSampler::TimelineSampler(const Timeline& timeline, std::vector<std::string> expressions)
    : timeline_(timeline), expressions_(std::move(expressions)) {
  const bool smooth = timeline.smooth;
  yaw_ = BuildTrack<double>(timeline, smooth, [](const Keyframe& k) { return k.yaw; });
  pitch_ = BuildTrack<double>(timeline, smooth, [](const Keyframe& k) { return k.pitch; });
  roll_ = BuildTrack<double>(timeline, smooth, [](const Keyframe& k) { return k.roll; });
  scale_ = BuildTrack<double>(timeline, smooth, [](const Keyframe& k) { return k.scale; });
  CheckScaleStaysUsable(timeline, scale_);
  offset_ = BuildTrack<Eigen::VectorXd>(timeline, smooth, [](const Keyframe& k) {
    return k.offset ? std::optional<Eigen::VectorXd>(*k.offset) : std::nullopt;
  });
  background_ = BuildTrack<Eigen::VectorXd>(timeline, false, [](const Keyframe& k) {
    return k.background ? std::optional<Eigen::VectorXd>(*k.background) : std::nullopt;
  });
  // Expression weights are mixed linearly (eased): weights summing to 1 stay so.
  expression_ = BuildTrack<Eigen::VectorXd>(timeline, false, [this](const Keyframe& k) {
    return k.expression ? std::optional<Eigen::VectorXd>(WeightsOf(k)) : std::nullopt;
  });
  blink_ = BuildTrack<double>(timeline, false, [](const Keyframe& k) { return k.blink; });
  gaze_ = BuildTrack<Eigen::VectorXd>(timeline, false, [](const Keyframe& k) {
    if (!k.gaze) return std::optional<Eigen::VectorXd>();
    return std::optional<Eigen::VectorXd>(
        k.gaze->camera ? Eigen::Vector3d(0, 0, 1)
                       : Eigen::Vector3d(k.gaze->degrees.x(), k.gaze->degrees.y(), 0));
  });
  if (timeline.blink.automatic)
    auto_blinks_.emplace(timeline.blink.seed, timeline.blink.per_minute);
  if (timeline.idle.amount > 0) idle_.emplace(timeline.idle.seed, timeline.idle.amount);
  for (const Keyframe& k : timeline.keyframes) {
    if (k.texture) texture_.emplace_back(k.time, TextureOf(k));
  }
}

Eigen::VectorXd TimelineSampler::WeightsOf(const Keyframe& key) const {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(expressions_.size()));
  for (const ExpressionWeight& e : *key.expression) {
    int index = -1;
    for (size_t i = 0; i < expressions_.size(); ++i) {
      if (expressions_[i] == e.name) index = static_cast<int>(i);
    }
    if (index < 0) {
      throw InputError(e.loc, "the actor has no expression '" + e.name + "'" +
                                  DidYouMeanHint(e.name, expressions_) +
                                  " (its expressions: " + JoinedList(expressions_) + ")");
    }
    w[index] = e.weight;
  }
  return w / w.sum();  // the loader made sure the sum is not 0
}

int TimelineSampler::TextureOf(const Keyframe& key) const {
  if (*key.texture == "blend") return -1;
  for (size_t i = 0; i < expressions_.size(); ++i) {
    if (expressions_[i] == *key.texture) return static_cast<int>(i);
  }
  std::vector<std::string> known = expressions_;
  known.insert(known.begin(), "blend");
  throw InputError(key.texture_loc,
                   "unknown texture '" + *key.texture + "'" + DidYouMeanHint(*key.texture, known) +
                       " (use blend, or one expression's photos only: " + JoinedList(expressions_) +
                       ")");
}

Eigen::VectorXd TimelineSampler::ExpressionWeightsAt(double seconds) const {
  if (expression_.empty()) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(expressions_.size()));
    if (w.size() > 0) w[0] = 1;
    return w;
  }
  return expression_.At(seconds);
}

std::vector<Blink> TimelineSampler::AutoBlinksBetween(double from, double to) const {
  if (!auto_blinks_) return {};
  std::vector<Blink> blinks = auto_blinks_->Between(from, to);
  if (blink_.empty()) return blinks;
  // While keyframes move the lids, they alone do (and a gap's worth around them).
  const double lo = blink_.keys().front().time - 0.5 * kMinBlinkGap;
  const double hi = blink_.keys().back().time + 0.5 * kMinBlinkGap;
  std::erase_if(blinks, [&](const Blink& b) { return b.end() > lo && b.start < hi; });
  return blinks;
}

double TimelineSampler::BlinkAt(double seconds) const {
  double amount = blink_.empty() ? 0 : blink_.At(seconds)[0];
  for (const Blink& b : AutoBlinksBetween(seconds, seconds)) {
    amount = std::max(amount, b.AmountAt(seconds));
  }
  return std::clamp(amount, 0.0, 1.0);  // an overshooting easing cannot open the lids wider
}

Eigen::Vector2d TimelineSampler::GazeAt(double seconds, const Pose& pose,
                                        const Eigen::Vector2d& saccade) const {
  Eigen::Vector2d gaze = saccade;
  if (!gaze_.empty()) {
    const Eigen::VectorXd v = gaze_.At(seconds);
    gaze += v.head<2>();
    if (v[2] != 0) gaze += v[2] * GazeAtCamera(pose);
  }
  // The eyes stop where they turn no further (an easing may also overshoot).
  return Eigen::Vector2d(std::clamp(gaze.x(), -kMaxGazeYaw, kMaxGazeYaw),
                         std::clamp(gaze.y(), -kMaxGazePitch, kMaxGazePitch));
}

IdleOffset TimelineSampler::IdleAt(double seconds) const {
  return idle_ ? idle_->At(seconds) : IdleOffset{};
}

FrameState TimelineSampler::At(double seconds) const {
  const Eigen::VectorXd zero1 = Eigen::VectorXd::Zero(1);
  FrameState s;
  s.pose.yaw = ValueOr(yaw_, seconds, zero1)[0];
  s.pose.pitch = ValueOr(pitch_, seconds, zero1)[0];
  s.pose.roll = ValueOr(roll_, seconds, zero1)[0];
  s.expression_weights = ExpressionWeightsAt(seconds);
  s.scale = ValueOr(scale_, seconds, Eigen::VectorXd::Ones(1))[0];
  s.offset = ValueOr(offset_, seconds, Eigen::VectorXd::Zero(2));
  s.background = ValueOr(background_, seconds, kDefaultBackground);
  s.blink = BlinkAt(seconds);
  Eigen::Vector2d saccade = Eigen::Vector2d::Zero();
  if (idle_) {
    const IdleOffset idle = idle_->At(seconds);
    AddIdleMotion(idle, timeline_.video.height, s);
    saccade = Eigen::Vector2d(idle.gaze_yaw, idle.gaze_pitch);
  }
  s.gaze = GazeAt(seconds, s.pose, saccade);
  if (!texture_.empty()) {
    s.texture_expression = texture_.front().second;
    for (const auto& [time, texture] : texture_) {
      if (time <= seconds) s.texture_expression = texture;
    }
  }
  return s;
}

std::ostream& operator<<(std::ostream& os, const FrameState& s) {
  os << "{yaw " << s.pose.yaw << ", pitch " << s.pose.pitch << ", roll " << s.pose.roll
     << ", weights [" << s.expression_weights.transpose() << "], texture " << s.texture_expression
     << ", scale " << s.scale << ", offset [" << s.offset.transpose() << "], background ["
     << s.background.transpose() << "], blink " << s.blink << ", gaze [" << s.gaze.transpose()
     << "]}";
  return os;
}

}  // namespace omokage
