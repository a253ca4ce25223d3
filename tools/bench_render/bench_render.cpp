// Benchmark of the main job, in one run on this machine:
//   1. speed: wall time of `omokage render` (synthesis + encoding, overlapped) against
//      libx264 encoding the same number of frames of the same size and settings alone
//      (from frames decoded beforehand, in memory); medians of --runs runs each;
//   2. memory: peak RSS of a long render against a short one (--memory).
// usage: bench_render [--sizes 640x640,1920x1080] [--frames 90] [--runs 3]
//                     [--actor builtin|files]
//                     [--memory SHORT_S:LONG_S] [--memory-size 320x320]
// --actor files renders the same synthetic actor written out once by `omokage actor
// synth --out` (its photos read from PNG files, as for any actor) instead of building
// the built-in one at start-up.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "video/mp4_probe.h"
#include "video/mp4_writer.h"

namespace fs = std::filesystem;

namespace {

// Decoded frames of the first render, the encoder-only run's input.
std::vector<omokage::testing::DecodedFrame> pool_;

struct Child {
  double seconds = 0;
  long max_rss_kb = 0;
  int status = -1;
};

// Runs omokage with `args`, measuring wall time and the child's peak RSS.
Child RunOmokage(const std::vector<std::string>& args) {
  std::vector<char*> argv = {const_cast<char*>(OMOKAGE_BINARY)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execv(OMOKAGE_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage = {};
  wait4(pid, &status, 0, &usage);
  Child c;
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.max_rss_kb = usage.ru_maxrss;
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The timeline's actor: builtin:synthetic, or the manifest written by `actor synth`.
std::string actor_ = "builtin:synthetic";

std::string WriteTimeline(const fs::path& dir, int w, int h, double seconds) {
  const fs::path p = dir / ("bench-" + std::to_string(w) + "x" + std::to_string(h) + "-" +
                            std::to_string(static_cast<int>(seconds * 10)) + ".yaml");
  std::ofstream(p) << "format: omokage-timeline/1\nactor: " << actor_ << "\n"
                   << "video: {width: " << w << ", height: " << h
                   << ", fps: 30, crf: 18, preset: medium}\n"
                   << "duration: " << seconds << "\nease: ease-in-out\nkeyframes:\n"
                   << "  - {time: 0, yaw: -30, pitch: 10, expression: {neutral: 1}}\n"
                   << "  - {time: " << seconds / 2
                   << ", yaw: 30, pitch: -10, expression: {smiling: 1}}\n"
                   << "  - {time: " << seconds << ", yaw: -20, expression: {angry: 1}}\n";
  return p.string();
}

// libx264 alone: `frames` frames from `pool` (played back and forth) at the same settings.
double EncodeOnly(const std::vector<omokage::testing::DecodedFrame>& pool, int w, int h, int frames,
                  const fs::path& out) {
  omokage::VideoSettings s;
  s.width = w;
  s.height = h;
  s.fps = 30;
  s.crf = 18;
  s.preset = "medium";
  const auto start = std::chrono::steady_clock::now();
  omokage::Mp4Writer writer(out.string(), s);
  const int n = static_cast<int>(pool.size());
  for (int i = 0; i < frames; ++i) {
    const int k = n == 1 ? 0 : (i / (n - 1)) % 2 == 0 ? i % (n - 1) : n - 1 - i % (n - 1);
    writer.WriteBgr(pool[k].bgr.data(), w * 3);
  }
  writer.Finish();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BenchSpeed(const fs::path& dir, int w, int h, int frames, int runs) {
  const std::string timeline = WriteTimeline(dir, w, h, frames / 30.0);
  const std::string out = (dir / "render.mp4").string();
  std::vector<double> render, encode;
  for (int r = 0; r < runs; ++r) {
    const Child c = RunOmokage({"render", timeline, "-o", out, "--quiet"});
    if (c.status != 0) {
      std::fprintf(stderr, "render failed (status %d)\n", c.status);
      return;
    }
    render.push_back(c.seconds);
    if (r == 0) {
      auto video = omokage::testing::ProbeVideo(out);
      video.frames.resize(std::min<size_t>(video.frames.size(), 30));
      // Interleaved with the renders so both see the same machine load.
      encode.push_back(EncodeOnly(video.frames, w, h, frames, dir / "encode.mp4"));
      pool_ = std::move(video.frames);
    } else {
      encode.push_back(EncodeOnly(pool_, w, h, frames, dir / "encode.mp4"));
    }
  }
  // Start-up (loading the timeline, building the actor and its engine) measured apart:
  // a render of a single frame.
  std::vector<double> startup;
  for (int r = 0; r < runs; ++r) {
    startup.push_back(
        RunOmokage({"render", timeline, "-o", out, "--quiet", "--frames", "0:1"}).seconds);
  }
  const double mr = Median(render), me = Median(encode), ms = Median(startup);
  std::printf(
      "%dx%d, %d frames, medium crf 18: render %.2f s (%.1f fps), libx264 alone %.2f s "
      "(%.1f fps), ratio %.2f; start-up %.2f s, render without start-up %.2f s "
      "(%.1f fps), ratio %.2f\n",
      w, h, frames, mr, frames / mr, me, frames / me, mr / me, ms, mr - ms, frames / (mr - ms),
      (mr - ms) / me);
  std::fflush(stdout);
  pool_.clear();
}

void BenchMemory(const fs::path& dir, int w, int h, double short_s, double long_s) {
  long rss[2] = {0, 0};
  double secs[2] = {0, 0};
  const double lengths[2] = {short_s, long_s};
  for (int i = 0; i < 2; ++i) {
    const std::string timeline = WriteTimeline(dir, w, h, lengths[i]);
    const Child c = RunOmokage({"render", timeline, "-o", (dir / "mem.mp4").string(), "--quiet"});
    if (c.status != 0) std::fprintf(stderr, "render failed (status %d)\n", c.status);
    rss[i] = c.max_rss_kb;
    secs[i] = c.seconds;
  }
  std::printf(
      "memory at %dx%d: %g s video peak RSS %.1f MB (%.0f s), %g s video %.1f MB (%.0f s), "
      "long/short %.3f\n",
      w, h, short_s, rss[0] / 1024.0, secs[0], long_s, rss[1] / 1024.0, secs[1],
      double(rss[1]) / rss[0]);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<int, int>> sizes = {{640, 640}, {1920, 1080}};
  int frames = 90, runs = 3, mem_w = 320, mem_h = 320;
  bool actor_files = false;
  double mem_short = 0, mem_long = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string opt = argv[i], val = argv[i + 1];
    if (opt == "--frames") frames = std::stoi(val);
    if (opt == "--runs") runs = std::stoi(val);
    if (opt == "--sizes") {
      sizes.clear();
      for (size_t at = 0; at < val.size();) {
        const size_t comma = std::min(val.find(',', at), val.size());
        int w = 0, h = 0;
        std::sscanf(val.substr(at, comma - at).c_str(), "%dx%d", &w, &h);
        if (w > 0 && h > 0) sizes.emplace_back(w, h);
        at = comma + 1;
      }
    }
    if (opt == "--memory") std::sscanf(val.c_str(), "%lf:%lf", &mem_short, &mem_long);
    if (opt == "--memory-size") std::sscanf(val.c_str(), "%dx%d", &mem_w, &mem_h);
    if (opt == "--actor") actor_files = val == "files";
  }
  const fs::path dir = fs::temp_directory_path() / ("bench-render-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::printf("cores: %u\n", std::max(1u, std::thread::hardware_concurrency()));
  if (actor_files) {
    const fs::path actor = dir / "actor";
    if (RunOmokage({"actor", "synth", "--out", actor.string()}).status != 0) {
      std::fprintf(stderr, "actor synth failed\n");
      return 1;
    }
    actor_ = (actor / "actor.yaml").string();
  }
  std::printf("actor: %s\n", actor_.c_str());
  for (const auto& [w, h] : sizes) BenchSpeed(dir, w, h, frames, runs);
  if (mem_long > 0) BenchMemory(dir, mem_w, mem_h, mem_short, mem_long);
  fs::remove_all(dir);
  return 0;
}
