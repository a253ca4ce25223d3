// Progress of a render on stderr: a bar on a terminal, plain lines otherwise.
#pragma once

#include <chrono>

namespace omokage {

class Progress {
 public:
  enum class Style { kNone, kBar, kLines };
  /// kBar when stderr is a terminal, else kLines; kNone when `quiet`.
  static Style StyleForStderr(bool quiet);

  Progress(Style style, int total_frames);
  /// `done` frames are encoded; redraws at most a few times a second.
  void Update(int done);
  /// The final line (frames, average fps, seconds).
  void Finish(int done);

 private:
  void Print(int done, bool final);

  using Clock = std::chrono::steady_clock;
  Style style_;
  int total_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_print_ = start_;
};

}  // namespace omokage
