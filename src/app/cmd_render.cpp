// omokage render TIMELINE.yaml [-o OUT] [--frames A:B] [--threads N] [--crf N]
//                [--preset P] [--data FILE [--truth]] [--subtitles FILE] [--quiet]
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/render_options.h"
#include "render/frame_data.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/subtitles.h"
#include "render/turned_away.h"
#include "timeline/output_name.h"
#include "timeline/sweep.h"
#include "timeline/timeline.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/interrupt.h"
#include "util/output_file.h"
#include "util/output_guard.h"
#include "video/output_folder.h"

namespace omokage {
namespace {

const char kUsage[] =
    "usage: omokage render TIMELINE.yaml [-o OUT] [--frames A:B] [--threads N]\n"
    "                      [--crf N] [--preset P] [--data FILE [--truth]]\n"
    "                      [--subtitles FILE] [--quiet]\n"
    "       omokage render SWEEP.yaml [-o DIR/%03d.mp4] [--data DIR/%03d.jsonl]\n"
    "                      [--manifest FILE] [--jobs N] [--variation K] [--manifest-only]\n\n"
    "Renders a timeline to a video, or to one picture per frame. The output's name says what:\n"
    "  OUT.mp4        H.264, yuv420p, faststart; the voice as AAC, the lines as subtitles\n"
    "  OUT.mov        ProRes 4444 with alpha (the person's matte); the voice as AAC\n"
    "  OUT.webm       VP9 with alpha (yuva420p); the voice as Opus\n"
    "  DIR/%05d.png   one RGBA PNG per frame, numbered by the timeline's frames (%d, %0Nd);\n"
    "                 DIR may be new (its parent must exist); no sound\n"
    "The alpha is the person's matte; where it is 0 the colour is the timeline's background\n"
    "(black with `background: none`). An MP4 has no alpha: `background: none` shows black.\n"
    "  -o OUT         output (default: the timeline's `output:`, else TIMELINE.mp4)\n"
    "  --frames A:B   only frames A..B-1 (frame i is at i/fps s; A or B may be left out);\n"
    "                 the piece's timestamps start at 0 and its voice is cut to the same\n"
    "                 frames, so pieces join without re-encoding:\n"
    "                 omokage join part1.mp4 part2.mp4 -o whole.mp4\n"
    "  --threads N    synthesis threads (default: one per core)\n"
    "  --crf N        quality 0..51, lower is better (default: the timeline's, else 18):\n"
    "                 libx264's for .mp4, VP9's for .webm; ProRes has none\n"
    "  --preset P     libx264 preset for .mp4, ultrafast..placebo (default: the timeline's,\n"
    "                 else medium)\n"
    "  --data FILE    also write what every frame shows, one row a frame: pose, expression\n"
    "                 weights, speech and phoneme, every feature point in output pixels\n"
    "                 and whether the frame shows it (FILE.jsonl: JSON Lines, FILE.csv)\n"
    "  --truth        with --data on builtin:synthetic: the true projections of its points\n"
    "  --subtitles FILE  the speech lines as subtitles, in the video's time (FILE.srt: SubRip,\n"
    "                 FILE.vtt: WebVTT)\n"
    "  --quiet        no progress on stderr\n"
    "A timeline with a `sweep:` section describes many videos (docs/sweeps.md): each\n"
    "variation is written to its own video and data file, numbered, and a manifest lists\n"
    "what each got:\n"
    "  -o PATTERN     the videos (default: the sweep's `output:`, else a folder named as\n"
    "                 the timeline beside it, %03d.mp4)\n"
    "  --data PATTERN their data files (default: the sweep's `data:`, else the videos'\n"
    "                 names as .jsonl)\n"
    "  --manifest FILE  one row per variation, .jsonl or .csv (default: the sweep's\n"
    "                 `manifest:`, else manifest.jsonl beside the videos)\n"
    "  --jobs N       variations rendered at once, 1..8 (default 1)\n"
    "  --variation K  only variation K (0-based), without the manifest: one piece of a\n"
    "                 sweep spread over machines (tools/render-parallel.sh)\n"
    "  --manifest-only  the manifest alone, nothing rendered\n"
    "Ctrl-C stops the render and leaves no output (exit status 130).\n";

int ParseFrameNumber(const std::string& text, const std::string& spec) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || value < 0 || value > 1000000000L) {
    throw InputError("--frames wants A:B with frame numbers A < B (e.g. 0:300), got '" + spec +
                     "'");
  }
  return static_cast<int>(value);
}

/// A `--frames` range as written: A:B, A: or :B (frame numbers; an end left out is open).
struct FrameSpec {
  std::string text;
  std::optional<int> first, end;
};

FrameSpec ParseFrameSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) {
    throw InputError("--frames wants A:B (half-open: frames A to B-1), e.g. 0:300; got '" + spec +
                     "'");
  }
  FrameSpec parsed{spec, std::nullopt, std::nullopt};
  if (colon > 0) parsed.first = ParseFrameNumber(spec.substr(0, colon), spec);
  if (colon + 1 < spec.size()) parsed.end = ParseFrameNumber(spec.substr(colon + 1), spec);
  return parsed;
}

/// [A, B) within the video's `count` frames.
std::pair<int, int> FrameRange(const FrameSpec& spec, int count) {
  const int a = spec.first.value_or(0);
  const int b = spec.end.value_or(count);
  if (a >= b || b > count) {
    throw InputError("--frames " + spec.text + " is not a range within the video's " +
                     std::to_string(count) +
                     " frames; give A:B with 0 <= A < B <= " + std::to_string(count));
  }
  return {a, b};
}

// Nothing is written when the output could not be: refused before the work.
void CheckOutput(const std::string& path, OutputKind kind) {
  if (kind != OutputKind::kPngFrames) return CheckOutputPath(path);
  CheckOutputFolder(ParseFramePattern(path)->folder);
}

// What an output leaves out of a timeline, said before the work.
void WarnAboutOutput(const Timeline& t, OutputKind kind) {
  if (kind == OutputKind::kPngFrames && !t.speech.empty()) {
    Warn(t.file +
         ": a PNG sequence has no sound, so the speech is not heard (the mouth "
         "still moves); render a .mp4, .mov or .webm for the voice");
  }
  if (kind == OutputKind::kMp4 && t.background_none) {
    Warn(t.file +
         ": an MP4 has no alpha, so `background: none` shows black; render a .mov, "
         ".webm or frames/%05d.png for a transparent background");
  }
}

// A file written beside the video (--data, --subtitles): its kind by its name, never the
// video itself. Checked before any frame is made, so a bad name costs no render.
void CheckSideOutput(const std::string& path, const std::string& option, bool name_fits,
                     const std::string& kinds, const std::string& video) {
  if (!name_fits && !IsSpecialFile(path)) {
    throw InputError(FileLoc{path}, option + " writes " + kinds);
  }
  CheckOutputPath(path);
  std::error_code ec;
  if (RenameTarget(path) == RenameTarget(video) || std::filesystem::equivalent(path, video, ec)) {
    throw InputError(FileLoc{path}, option + " and the video are the same file; give two names");
  }
}

// --truth only adds to --data, and only the synthetic actor has a truth.
void CheckTruth(const std::optional<std::string>& data, bool truth, const Timeline& timeline) {
  if (truth && !data) throw InputError("--truth adds true points to --data FILE; give --data too");
  if (truth && timeline.actor != "builtin:synthetic") {
    throw InputError(timeline.actor_loc,
                     "--truth: true points exist only for the built-in synthetic actor "
                     "(actor: builtin:synthetic); leave out --truth");
  }
}

// The options of a sweep mean nothing for one timeline.
void CheckNoSweepOptions(const ParsedArgs& args) {
  for (const char* option : {"jobs", "variation", "manifest"}) {
    if (args.Get(option)) {
      throw InputError(std::string("--") + option +
                       " is for a sweep (a timeline with a `sweep:` "
                       "section, docs/sweeps.md); this timeline has none");
    }
  }
  if (args.Has("manifest-only")) {
    throw InputError(
        "--manifest-only is for a sweep (a timeline with a `sweep:` section); "
        "this timeline has none");
  }
}

std::string DefaultOutput(const Timeline& t) {
  if (!t.output.empty()) return t.output;
  return std::filesystem::path(t.file).replace_extension(".mp4").string();
}

}  // namespace

int RunRender(const Args& argv) {
  const ParsedArgs args = ParseArgs("render", argv,
                                    {"output", "frames", "threads", "crf", "preset", "data",
                                     "subtitles", "jobs", "variation", "manifest"},
                                    {"quiet", "help", "truth", "manifest-only"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (args.positional.size() != 1) {
    throw InputError("render wants one TIMELINE.yaml (see 'omokage render --help')");
  }
  if (IsSweepText(ReadWholeFile(args.positional[0]))) return RunRenderSweep(args);
  CheckNoSweepOptions(args);
  InstallInterruptHandlers();
  const Timeline timeline = LoadTimeline(args.positional[0]);
  RenderJob job;
  job.output = args.Get("output").value_or(DefaultOutput(timeline));
  CheckNotAnInput(job.output);  // first: overwriting the timeline is the worse slip
  job.kind = KindOfOutput(job.output);
  CheckOutput(job.output, job.kind);
  job.encoder = EncoderFor(timeline, args);
  const FrameSpec frame_spec = ParseFrameSpec(args.Get("frames").value_or(":"));
  if (auto threads = args.GetInt("threads")) {
    if (*threads < 1 || *threads > 256) {
      throw InputError("--threads wants 1..256, got " + std::to_string(*threads));
    }
    job.threads = *threads;
  }
  job.quiet = args.Has("quiet");
  const std::optional<std::string> data = args.Get("data"), subtitles = args.Get("subtitles");
  if (data) {
    CheckSideOutput(*data, "--data", IsFrameDataFileName(*data),
                    "JSON Lines or CSV; give a name ending in .jsonl or .csv", job.output);
  }
  if (subtitles) {
    CheckSideOutput(*subtitles, "--subtitles", IsSubtitleFileName(*subtitles),
                    "SubRip or WebVTT; give a name ending in .srt or .vtt", job.output);
  }
  CheckTruth(data, args.Has("truth"), timeline);
  CheckMemoryFits(job, args.positional[0]);
  // The speech is spoken here, and the video's length depends on where it ends.
  const FrameRenderer frames(timeline);
  std::tie(job.first_frame, job.end_frame) =
      FrameRange(frame_spec, VideoLengthOf(frames).FrameCount());
  for (const std::string& warning : TurnedAwayFrames(frames, job.first_frame, job.end_frame)) {
    Warn(args.positional[0] + ": " + warning);
  }
  WarnAboutOutput(timeline, job.kind);
  if (const std::string gaze = GazeIgnoredWarning(frames); !gaze.empty()) {
    Warn(args.positional[0] + ": " + gaze);
  }
  const int status = RenderVideo(frames, job);
  if (status == 0 && data) {
    WriteFrameData(frames, job.first_frame, job.end_frame, *data, args.Has("truth"));
  }
  if (status == 0 && subtitles) {
    WriteFileAtomically(
        *subtitles,
        FormatSubtitles(SubtitleCues(frames, job.first_frame, job.end_frame), *subtitles));
  }
  return status;
}

}  // namespace omokage
