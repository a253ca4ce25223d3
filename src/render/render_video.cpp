#include "render/render_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/progress.h"
#include "render/subtitles.h"
#include "util/error.h"
#include "util/image_file.h"
#include "util/interrupt.h"
#include "util/output_file.h"
#include "video/alpha_video_writer.h"
#include "video/output_folder.h"

namespace omokage {
namespace {

/// A frame as the output wants it: the colour, and the matte for an output with alpha,
/// or the frame's file as a PNG sequence stores it (made by the synthesis threads).
struct RenderedFrame {
  cv::Mat colour;
  cv::Mat matte;    ///< empty without alpha
  std::string png;  ///< the encoded file, when the output takes one (then colour is empty)

  bool empty() const { return colour.empty() && png.empty(); }  ///< a signal came instead
};

/// Where the frames go, in order; nothing shows at the destination until Commit.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Whether the frames need the person's matte.
  virtual bool wants_matte() const { return true; }
  /// Work on a frame that may be done on the synthesis threads, out of order.
  virtual void Prepare(RenderedFrame&) const {}
  virtual void Write(int index, const RenderedFrame& frame) = 0;
  /// Flushes what is encoded and closes it (but does not move it into place).
  virtual void Finish() = 0;
  virtual void Commit() = 0;
};

/// Frames rendered out of order, handed to the encoder in order. A worker may claim a
/// frame only while it is fewer than `capacity` frames ahead of the encoder.
class ReorderQueue {
 public:
  ReorderQueue(int first, int end, int capacity)
      : next_claim_(first), next_take_(first), end_(end), capacity_(capacity) {}

  /// The next frame a worker should render, or -1 when there is none or work stopped.
  int Claim() {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return stopped_ || next_claim_ < next_take_ + capacity_; });
    if (stopped_ || next_claim_ >= end_) return -1;
    return next_claim_++;
  }

  void Put(int index, RenderedFrame frame) {
    std::lock_guard lock(mutex_);
    ready_[index] = std::move(frame);
    arrived_.notify_all();
  }

  void Fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = error;
    stopped_ = true;
    arrived_.notify_all();
    room_.notify_all();
  }

  /// Frame `index` (the next in order) once rendered; an empty one when a signal came.
  /// Rethrows a worker's error.
  RenderedFrame Take(int index) {
    std::unique_lock lock(mutex_);
    while (true) {
      if (error_) std::rethrow_exception(error_);
      if (InterruptSignal() != 0) return {};
      auto it = ready_.find(index);
      if (it != ready_.end()) {
        RenderedFrame frame = std::move(it->second);
        ready_.erase(it);
        next_take_ = index + 1;
        room_.notify_all();
        return frame;
      }
      // Wakes now and then to notice a signal even while every worker is busy.
      arrived_.wait_for(lock, std::chrono::milliseconds(50));
    }
  }

  void Stop() {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    room_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable room_, arrived_;
  std::map<int, RenderedFrame> ready_;
  int next_claim_, next_take_, end_, capacity_;
  bool stopped_ = false;
  std::exception_ptr error_;
};

/// The synthesis threads; stopped and joined on destruction, whatever happened.
class Workers {
 public:
  Workers(const FrameRenderer& frames, const FrameSink& sink, ReorderQueue& queue, int count)
      : queue_(queue) {
    for (int i = 0; i < count; ++i) {
      threads_.emplace_back([&frames, &sink, &queue] {
        try {
          for (int index = queue.Claim(); index >= 0; index = queue.Claim()) {
            RenderedFrame frame;
            frame.colour = sink.wants_matte() ? frames.RenderMatted(index, 1, frame.matte)
                                              : frames.Render(index, 1);
            sink.Prepare(frame);
            queue.Put(index, std::move(frame));
          }
        } catch (...) {
          queue.Fail(std::current_exception());
        }
      });
    }
  }
  ~Workers() {
    queue_.Stop();
    for (auto& t : threads_) t.join();
  }

 private:
  ReorderQueue& queue_;
  std::vector<std::thread> threads_;
};

int SynthesisThreads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// The timeline's voice during frames [first, end), starting at frame `first` (a
/// range's file starts there), if it has one.
std::optional<Sound> AudioOfRange(const FrameRenderer& frames, int first, int end) {
  const Sound* full = frames.audio();
  if (!full) return std::nullopt;
  const auto sample_at = [&](int frame) {
    const double seconds = frames.timeline().FrameTime(frame);
    return std::min<int64_t>(full->length, std::llround(seconds * full->sample_rate));
  };
  return full->Cut(sample_at(first), sample_at(end));
}

class Mp4Sink : public FrameSink {
 public:
  Mp4Sink(const std::string& output, const VideoSettings& settings, const Sound* audio,
          const std::vector<SubtitleCue>& subtitles)
      : out_(output), writer_(out_.temp_path(), settings, audio, subtitles) {}
  bool wants_matte() const override { return false; }
  void Write(int, const RenderedFrame& frame) override {
    writer_.WriteBgr(frame.colour.data, static_cast<int>(frame.colour.step));
  }
  void Finish() override { writer_.Finish(); }
  void Commit() override { out_.Commit(); }

 private:
  OutputFile out_;
  Mp4Writer writer_;
};

class AlphaVideoSink : public FrameSink {
 public:
  AlphaVideoSink(const std::string& output, AlphaCodec codec, const VideoSettings& settings,
                 const Sound* audio)
      : out_(output), writer_(out_.temp_path(), codec, settings, audio) {}
  void Write(int, const RenderedFrame& frame) override {
    writer_.Write(frame.colour.data, static_cast<int>(frame.colour.step), frame.matte.data,
                  static_cast<int>(frame.matte.step));
  }
  void Finish() override { writer_.Finish(); }
  void Commit() override { out_.Commit(); }

 private:
  OutputFile out_;
  AlphaVideoWriter writer_;
};

/// One RGBA PNG per frame, named by the timeline's frame number.
class PngFramesSink : public FrameSink {
 public:
  explicit PngFramesSink(const FramePattern& pattern)
      : pattern_(pattern), folder_(pattern.folder) {}
  // PNG encoding takes longer than synthesis: the synthesis threads share it.
  void Prepare(RenderedFrame& frame) const override {
    cv::Mat bgra;
    const cv::Mat planes[] = {frame.colour, frame.matte};
    cv::merge(planes, 2, bgra);
    frame.png = EncodeImage(bgra, ".png");
    frame.colour.release();  // back to the frame pool
    frame.matte.release();
  }
  void Write(int index, const RenderedFrame& frame) override {
    names_.push_back(pattern_.FileName(index));
    const std::string path = folder_.TempPath(names_.back());
    std::ofstream file(path, std::ios::binary);
    file.write(frame.png.data(), static_cast<std::streamsize>(frame.png.size()));
    file.close();
    if (!file) throw Failure("cannot write " + path + " (disk full?)");
  }
  void Finish() override {}
  void Commit() override { folder_.Commit(names_); }

 private:
  FramePattern pattern_;
  OutputFolder folder_;
  std::vector<std::string> names_;
};

std::unique_ptr<FrameSink> SinkFor(const FrameRenderer& frames, const RenderJob& job,
                                   const Sound* audio) {
  switch (job.kind) {
    case OutputKind::kMp4:
      return std::make_unique<Mp4Sink>(job.output, job.encoder, audio,
                                       SubtitleCues(frames, job.first_frame, job.end_frame));
    case OutputKind::kMov:
      return std::make_unique<AlphaVideoSink>(job.output, AlphaCodec::kProRes4444, job.encoder,
                                              audio);
    case OutputKind::kWebm:
      return std::make_unique<AlphaVideoSink>(job.output, AlphaCodec::kVp9, job.encoder, audio);
    case OutputKind::kPngFrames:
      break;
  }
  const std::optional<FramePattern> pattern = ParseFramePattern(job.output);
  if (!pattern) throw Failure("render: " + job.output + " is not a PNG sequence's name");
  return std::make_unique<PngFramesSink>(*pattern);
}

}  // namespace

VideoLength VideoLengthOf(const FrameRenderer& frames) {
  const Sound* voice = frames.audio();
  const double voice_end = voice ? voice->Seconds() : 0;
  return VideoLength(frames.timeline(), voice_end);
}

int RenderVideo(const FrameRenderer& frames, const RenderJob& job) {
  const int threads = SynthesisThreads(job.threads);
  const int total = job.end_frame - job.first_frame;
  // From here on the work notices a signal between frames and removes its output itself.
  const InterruptPolling polling;
  const bool sound = job.kind != OutputKind::kPngFrames;
  const std::optional<Sound> audio =
      sound ? AudioOfRange(frames, job.first_frame, job.end_frame) : std::nullopt;
  const std::unique_ptr<FrameSink> sink = SinkFor(frames, job, audio ? &*audio : nullptr);
  ReorderQueue queue(job.first_frame, job.end_frame, threads * kFramesInFlightPerThread);
  Progress progress(Progress::StyleForStderr(job.quiet), total);
  {
    Workers workers(frames, *sink, queue, threads);
    for (int index = job.first_frame; index < job.end_frame; ++index) {
      const RenderedFrame frame = queue.Take(index);
      if (frame.empty()) break;  // interrupted
      sink->Write(index, frame);
      progress.Update(index + 1 - job.first_frame);
    }
  }
  if (const int signal = InterruptSignal(); signal != 0) {
    if (!job.quiet)
      std::fprintf(stderr, "\nomokage: interrupted; %s not written\n", job.output.c_str());
    return 128 + signal;  // the sink deletes its temporary file or folder
  }
  sink->Finish();
  if (const int signal = InterruptSignal(); signal != 0) return 128 + signal;
  sink->Commit();
  progress.Finish(total);
  return 0;
}

}  // namespace omokage
