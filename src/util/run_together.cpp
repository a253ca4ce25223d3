#include "util/run_together.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace omokage {
namespace {

// The helper threads of one calling thread. Helper k runs work(k + 1) of each job that
// wants it; the caller waits until every wanted helper is done.
class Helpers {
 public:
  Helpers() = default;
  Helpers(const Helpers&) = delete;
  Helpers& operator=(const Helpers&) = delete;
  ~Helpers() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  void Run(int helpers, const std::function<void(int)>& work) {
    while (static_cast<int>(threads_.size()) < helpers) {
      const int index = static_cast<int>(threads_.size());
      threads_.emplace_back([this, index] { Serve(index); });
    }
    {
      const std::lock_guard lock(mutex_);
      work_ = &work;
      wanted_ = helpers;
      pending_ = helpers;
      error_ = nullptr;
      ++job_;
    }
    wake_.notify_all();
    std::exception_ptr own;
    try {
      work(0);
    } catch (...) {
      own = std::current_exception();
    }
    SpinUntil([this] { return pending_.load() == 0; });
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    if (own) std::rethrow_exception(own);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  // Waits a little for `ready` before the caller sleeps on a condition: waking a
  // sleeping thread takes tens of microseconds, a good part of a small frame's job.
  template <typename Ready>
  static void SpinUntil(Ready ready) {
    for (int i = 0; i < 4000 && !ready(); ++i) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
  }

  void Serve(int index) {
    uint64_t seen = 0;
    // A job this helper has not run and is wanted for (one it is not wanted for leaves it
    // asleep: spinning there would take a core from those that work).
    const auto mine = [&] { return job_.load() != seen && index < wanted_.load(); };
    for (;;) {
      const std::function<void(int)>* work = nullptr;
      SpinUntil(mine);
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || mine(); });
        if (stop_) return;
        seen = job_;
        work = work_;
      }
      std::exception_ptr error;
      try {
        (*work)(index + 1);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard lock(mutex_);
      if (error && !error_) error_ = error;
      if (--pending_ == 0) done_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  const std::function<void(int)>* work_ = nullptr;
  std::atomic<int> wanted_{0}, pending_{0};
  std::atomic<uint64_t> job_{0};
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace

int RunTogetherWidth(int threads) {
  // More threads than cores only wait for each other.
  static const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::clamp(threads, 1, cores);
}

void RunTogether(int threads, const std::function<void(int)>& work) {
  threads = RunTogetherWidth(threads);
  if (threads <= 1) return work(0);
  // One set per calling thread: callers never wait for each other's helpers.
  static thread_local Helpers helpers;
  helpers.Run(threads - 1, work);
}

}  // namespace omokage
