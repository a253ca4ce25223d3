#include "render/render_sweep.h"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <new>
#include <set>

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

/// Variations done, on stderr: in place on a terminal, a line each otherwise.
class SweepProgress {
 public:
  SweepProgress(bool quiet, int total) : style_(Progress::StyleForStderr(quiet)), total_(total) {}
  /// `done` variations are done, `item` the last; from any worker process.
  void Done(const SweepItem& item, int done) {
    if (style_ == Progress::Style::kNone) return;
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    const char* end = style_ == Progress::Style::kBar ? "\033[K\r" : "\n";
    std::fprintf(stderr, "render: %d/%d variations, %.1f s (%s)%s", done, total_, seconds,
                 item.job.output.c_str(), end);
    if (done == total_ && style_ == Progress::Style::kBar) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  Progress::Style style_;
  int total_;
  Clock::time_point start_ = Clock::now();
};

// What the workers share (an anonymous shared mapping): the next variation to take,
// whether one failed, and how many are done.
struct SharedQueue {
  std::atomic<int> next{0};
  std::atomic<int> failed{0};
  std::atomic<int> done{0};
};

// The shared queue, mapped before the workers are forked; unmapped when it goes.
class SharedQueueMapping {
 public:
  SharedQueueMapping() {
    void* memory = ::mmap(nullptr, sizeof(SharedQueue), PROT_READ | PROT_WRITE,
                          MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) throw Failure("cannot share the sweep's queue between processes");
    queue_ = new (memory) SharedQueue;
  }
  ~SharedQueueMapping() { ::munmap(queue_, sizeof(SharedQueue)); }
  SharedQueueMapping(const SharedQueueMapping&) = delete;
  SharedQueueMapping& operator=(const SharedQueueMapping&) = delete;
  SharedQueue& operator*() const { return *queue_; }

 private:
  SharedQueue* queue_ = nullptr;
};

// A worker: renders variations taken from the queue, one after another, until none is
// left, one failed or a signal came; its status is the first failing RenderItem's (2 or
// 1 for an error it printed), else 0. Its videos are the same bytes whatever it rendered
// before, because the heap's fresh memory is filled with a constant (docs/sweeps.md#cost).
int WorkThroughQueue(const std::vector<SweepItem>& items, const SweepRun& run, EngineCache& engines,
                     SharedQueue& queue, SweepProgress& progress) {
  EspeakAfterFork();
  while (queue.failed.load() == 0 && InterruptSignal() == 0) {
    const int k = queue.next.fetch_add(1);
    if (k >= static_cast<int>(items.size())) return 0;
    const SweepItem& item = items[static_cast<size_t>(k)];
    int status = 1;
    try {
      status = RenderItem(item, run, engines.For(item.variation->timeline), false);
    } catch (const InputError& e) {
      std::fprintf(stderr, "omokage: error: %s\n", e.what());
      status = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "omokage: error: %s\n", Printable(e.what()).c_str());
      status = 1;
    }
    if (status != 0) {
      queue.failed.store(1);
      return status;
    }
    progress.Done(item, queue.done.fetch_add(1) + 1);
  }
  return 0;
}

// Forks one worker (WorkThroughQueue) sharing the loaded actors with this process. Only
// the main thread forks, while no other thread runs: a child forked beside a running
// thread can inherit a lock that thread held (the allocator's, under AddressSanitizer)
// and wait on it for ever.
pid_t StartWorker(const std::vector<SweepItem>& items, const SweepRun& run, EngineCache& engines,
                  SharedQueue& queue, SweepProgress& progress) {
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) throw Failure("cannot start a process to render the sweep");
  if (child > 0) return child;
  int status = 1;
  try {
    status = WorkThroughQueue(items, run, engines, queue, progress);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omokage: error: %s\n", Printable(e.what()).c_str());
  }
  std::fflush(nullptr);
  ::_exit(status);
}

// The exit status a child's wait status stands for.
int ExitStatusOf(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  return WIFSIGNALED(wait_status) ? 128 + WTERMSIG(wait_status) : 1;
}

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
  // Loaded here, before the workers are forked, once.
  for (const SweepItem& item : items) engines.For(item.variation->timeline);
  const SharedQueueMapping queue;
  std::set<pid_t> running;
  const int workers = std::clamp(run.jobs, 1, std::max(1, static_cast<int>(items.size())));
  for (int w = 0; w < workers; ++w)
    running.insert(StartWorker(items, run, engines, *queue, progress));
  int status = 0;
  while (!running.empty()) {
    int wait_status = 0;
    const pid_t done = ::waitpid(-1, &wait_status, 0);
    if (done < 0 && errno == EINTR) continue;
    if (done < 0) throw Failure("lost the processes rendering the sweep");
    if (running.erase(done) == 0) continue;  // not a worker (the speech server)
    const int s = ExitStatusOf(wait_status);
    if (s != 0 && status == 0) status = s;
  }
  if (status != 0) return status;
  if (const int signal = InterruptSignal(); signal != 0) return 128 + signal;
  if ((*queue).done.load() != static_cast<int>(items.size())) return 1;  // a worker was lost
  return 0;
}

}  // namespace omokage
