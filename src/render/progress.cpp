#include "render/progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace omokage {

Progress::Style Progress::StyleForStderr(bool quiet) {
  if (quiet) return Style::kNone;
  return ::isatty(STDERR_FILENO) ? Style::kBar : Style::kLines;
}

Progress::Progress(Style style, int total_frames) : style_(style), total_(total_frames) {}

void Progress::Update(int done) {
  if (style_ == Style::kNone) return;
  const auto now = Clock::now();
  // A terminal redraws in place; a log gets a line every few seconds.
  const auto interval =
      style_ == Style::kBar ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  if (now - last_print_ < interval) return;
  last_print_ = now;
  Print(done, false);
}

void Progress::Finish(int done) {
  if (style_ == Style::kNone) return;
  Print(done, true);
}

void Progress::Print(int done, bool final) {
  const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  const double fps = seconds > 0 ? done / seconds : 0;
  const int eta = fps > 0 ? static_cast<int>((total_ - done) / fps + 0.5) : 0;
  char tail[96];
  if (final) {
    std::snprintf(tail, sizeof(tail), "%d/%d frames, %.1f fps, %.1f s", done, total_, fps, seconds);
  } else {
    std::snprintf(tail, sizeof(tail), "%d/%d frames, %.1f fps, ETA %d:%02d", done, total_, fps,
                  eta / 60, eta % 60);
  }
  if (style_ == Style::kLines) {
    std::fprintf(stderr, "render: %s\n", tail);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  std::fprintf(stderr, "\r[%s] %s\033[K%s", bar.c_str(), tail, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace omokage
