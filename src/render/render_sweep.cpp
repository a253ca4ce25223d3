#include "render/render_sweep.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "render/frame_data.h"
#include "render/progress.h"
#include "render/turned_away.h"
#include "speech/espeak_voice.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/printable.h"

namespace omokage {
namespace {

std::string Named(const SweepItem& item) {
  return item.variation->timeline.file + ", variation " + std::to_string(item.variation->index);
}

// Speaking a variation's lines sends stderr aside for a moment (speech/espeak_voice.h):
// messages of the other variations wait for it.
std::mutex& ConsoleMutex() {
  static std::mutex mutex;
  return mutex;
}

// `shared_console`: other threads of this process may print meanwhile.
std::unique_ptr<FrameRenderer> Bound(const Timeline& timeline,
                                     std::shared_ptr<const FaceEngine> engine,
                                     bool shared_console) {
  std::unique_lock<std::mutex> lock;
  if (shared_console) lock = std::unique_lock(ConsoleMutex());
  return std::make_unique<FrameRenderer>(timeline, std::move(engine));
}

// Renders one variation's video and data file; the status of RenderVideo.
int RenderItem(const SweepItem& item, const SweepRun& run, std::shared_ptr<const FaceEngine> engine,
               bool shared_console) {
  const std::unique_ptr<FrameRenderer> bound =
      Bound(item.variation->timeline, std::move(engine), shared_console);
  const FrameRenderer& frames = *bound;
  RenderJob job = item.job;
  job.first_frame = 0;
  job.end_frame = VideoLengthOf(frames).FrameCount();
  job.quiet = true;  // the sweep's progress counts variations, not frames
  for (const std::string& warning : TurnedAwayFrames(frames, job.first_frame, job.end_frame)) {
    std::unique_lock<std::mutex> lock;
    if (shared_console) lock = std::unique_lock(ConsoleMutex());
    Warn(Named(item) + ": " + warning);
  }
  const int status = RenderVideo(frames, job);
  if (status == 0) WriteFrameData(frames, job.first_frame, job.end_frame, item.data, run.truth);
  return status;
}

// Starts one variation in a child process forked for it, which shares the loaded actor
// with this one; the child's exit status is RenderItem's, or 2 or 1 for an error it
// printed. libx264 gave other bytes for the same frames when other videos had been
// encoded in the same process before (the pictures alike, the bitstream not), so each
// video gets an encoder in a process that has run none: the same bytes as
// `--variation K` alone. Only the main thread forks, while no other thread runs: a
// child forked beside a running thread can inherit a lock that thread held (the
// allocator's, under AddressSanitizer) and wait on it for ever.
pid_t StartItemInChild(const SweepItem& item, const SweepRun& run, EngineCache& engines) {
  // Loaded here, before the fork, once.
  std::shared_ptr<const FaceEngine> engine = engines.For(item.variation->timeline);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) throw Failure("cannot start a process for " + Named(item));
  if (child > 0) return child;
  int status = 1;
  try {
    EspeakAfterFork();
    status = RenderItem(item, run, std::move(engine), false);
  } catch (const InputError& e) {
    std::fprintf(stderr, "omokage: error: %s\n", e.what());
    status = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omokage: error: %s\n", Printable(e.what()).c_str());
    status = 1;
  }
  std::fflush(nullptr);
  ::_exit(status);
}

// The exit status a child's wait status stands for.
int ExitStatusOf(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  return WIFSIGNALED(wait_status) ? 128 + WTERMSIG(wait_status) : 1;
}

/// Variations done, on stderr: in place on a terminal, a line each otherwise.
class SweepProgress {
 public:
  SweepProgress(bool quiet, int total) : style_(Progress::StyleForStderr(quiet)), total_(total) {}
  void Done(const SweepItem& item) {
    if (style_ == Progress::Style::kNone) return;
    std::lock_guard lock(ConsoleMutex());
    ++done_;
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    const char* end = style_ == Progress::Style::kBar ? "\033[K\r" : "\n";
    std::fprintf(stderr, "render: %d/%d variations, %.1f s (%s)%s", done_, total_, seconds,
                 item.job.output.c_str(), end);
    if (done_ == total_ && style_ == Progress::Style::kBar) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  Progress::Style style_;
  int total_, done_ = 0;
  Clock::time_point start_ = Clock::now();
};

}  // namespace

void CheckSweepItems(const std::vector<SweepItem>& items, EngineCache& engines) {
  for (const SweepItem& item : items) {
    const Timeline& timeline = item.variation->timeline;
    const TimelineSampler sampler(timeline, engines.For(timeline)->actor().expressions);
  }
}

int RenderSweep(const std::vector<SweepItem>& items, const SweepRun& run, EngineCache& engines) {
  // Signals are noticed between variations and frames; outputs in progress are removed.
  const InterruptPolling polling;
  SweepProgress progress(run.quiet, static_cast<int>(items.size()));
  std::map<pid_t, size_t> running;  // child -> its item
  size_t next = 0;
  int status = 0;
  const auto may_start = [&] {
    return next < items.size() && status == 0 && InterruptSignal() == 0 &&
           static_cast<int>(running.size()) < run.jobs;
  };
  while (may_start() || !running.empty()) {
    if (may_start()) {
      running[StartItemInChild(items[next], run, engines)] = next;
      ++next;
      continue;
    }
    int wait_status = 0;
    const pid_t done = ::waitpid(-1, &wait_status, 0);
    if (done < 0 && errno == EINTR) continue;
    if (done < 0) throw Failure("lost the processes rendering the sweep");
    const auto it = running.find(done);
    if (it == running.end()) continue;  // not a variation (the speech server)
    const int s = ExitStatusOf(wait_status);
    if (s == 0) progress.Done(items[it->second]);
    if (s != 0 && status == 0) status = s;
    running.erase(it);
  }
  if (status != 0) return status;
  if (const int signal = InterruptSignal(); signal != 0) return 128 + signal;
  return 0;
}

}  // namespace omokage
