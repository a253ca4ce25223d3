// omokage cues TIMELINE -o cues.tsv|cues.json|cues.dat [--fps N] [--line N]: the mouth
// cues of a timeline's speech, for animating another character (Blender, Moho, Live2D) to
// the same voice (docs/mouth-cues.md).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/cli_args.h"
#include "app/commands.h"
#include "speech/cue_files.h"
#include "speech/speech_line.h"
#include "speech/speech_track.h"
#include "timeline/timeline.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/file_name.h"
#include "util/output_file.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage cues TIMELINE.yaml -o CUES.tsv|CUES.json|CUES.dat [--fps N] [--line N]\n"
    "\n"
    "Writes the mouth cues omokage animates the timeline's speech with: every line, text\n"
    "(spoken by espeak-ng) or recorded, on the video's clock, as the shapes animators'\n"
    "tools use (docs/mouth-cues.md), so that another character can say the same lines:\n"
    "  .tsv    Rhubarb Lip Sync's TSV: SECONDS<TAB>SHAPE lines, shapes A-H and X\n"
    "  .json   Rhubarb Lip Sync's JSON: {\"metadata\": ..., \"mouthCues\": [...]}\n"
    "  .dat    a Moho switch file (Papagayo's): MohoSwitch1, then FRAME SHAPE lines in\n"
    "          Preston Blair's names (AI, E, O, U, etc, L, WQ, MBP, FV, rest)\n"
    "One cue per phoneme (a shape may repeat), X or rest where no line speaks, and a\n"
    "closing X or rest at the end of the last line. Times are those of the sounds: omokage\n"
    "shows each shape 20 ms ahead of its sound and glides between shapes; the tools that\n"
    "read these files add their own lead. A file written here reads back as a recorded\n"
    "line's timing: (for a line at 0 s with the same recording, or any line's cues taken\n"
    "with --line) and drives the same mouth.\n"
    "\n"
    "  -o, --output FILE   the cue file to write (its extension chooses the format)\n"
    "  --fps N             the frame rate a .dat file counts frames in (default 24; frame 1\n"
    "                      is 0 s, times are rounded to the nearest frame)\n"
    "  --line N            the cues of the Nth speech line alone (1 = the earliest), on the\n"
    "                      line's own clock: 0 s is where it starts, as in its timing file\n";

constexpr const char* kFormats = ".tsv (Rhubarb TSV), .json (Rhubarb JSON) or .dat (Moho switch)";

std::string FormatName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".json") return "Rhubarb JSON";
  if (ext == ".dat") return "Moho switch";
  return "Rhubarb TSV";
}

void CheckCueOutput(const std::string& path) {
  if (!IsCueFileName(path)) {
    throw InputError(FileLoc{path}, "cues writes " + std::string(kFormats) +
                                        "; give an output name ending in one of them");
  }
  CheckOutputPath(path);
}

double FpsOption(const ParsedArgs& parsed, const std::string& output) {
  const auto fps = parsed.GetDouble("fps");
  if (!fps) return kDefaultMohoFps;
  if (LowerExtension(output) != ".dat") {
    throw InputError("cues: --fps counts the frames of a .dat file, and " + output +
                     " is not one; remove --fps");
  }
  if (*fps < 1 || *fps > 1000) {
    throw InputError("cues: --fps " + *parsed.Get("fps") +
                     " is out of range; give a frame rate from 1 to 1000, e.g. --fps 24");
  }
  return *fps;
}

// The speech lines the cues are of: all of them, or with --line N the Nth in time order
// alone, moved to 0 s so that its cues are on its own clock.
std::vector<SpeechLine> LinesOfCues(const ParsedArgs& parsed, const Timeline& timeline) {
  const auto number = parsed.GetInt("line");
  if (!number) return timeline.speech;
  const int count = static_cast<int>(timeline.speech.size());
  if (*number < 1 || *number > count) {
    throw InputError("cues: --line " + *parsed.Get("line") + " is not a line of " + timeline.file +
                     ", which has " + std::to_string(count) + " speech line(s); give --line 1 to " +
                     std::to_string(count));
  }
  std::vector<SpeechLine> by_time = timeline.speech;
  std::stable_sort(by_time.begin(), by_time.end(),
                   [](const SpeechLine& a, const SpeechLine& b) { return a.time < b.time; });
  SpeechLine line = by_time[*number - 1];
  line.time = 0;
  return {line};
}

}  // namespace

int RunCues(const Args& args) {
  const ParsedArgs parsed = ParseArgs("cues", args, {"output", "fps", "line"}, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.size() != 1) {
    throw InputError("cues: give exactly one timeline (see 'omokage cues --help')");
  }
  const auto output = parsed.Get("output");
  if (!output)
    throw InputError("cues: -o CUES.tsv|CUES.json|CUES.dat is missing (see 'omokage cues --help')");
  CheckCueOutput(*output);
  const double fps = FpsOption(parsed, *output);
  const Timeline timeline = LoadTimeline(parsed.positional[0]);
  if (timeline.speech.empty()) {
    throw InputError(FileLoc{timeline.file},
                     "the timeline has no speech, so no mouth cues; add a speech: line");
  }
  const SpeechTrack track = SynthesizeSpeech(LinesOfCues(parsed, timeline));
  const std::vector<MouthCue> cues = MouthCuesOf(track.phonemes, track.end_time);
  WriteOutputFile(*output, FormatMouthCues(cues, *output, fps));
  std::cerr << "omokage: wrote " << *output << ": " << cues.size() << " cues over "
            << track.end_time << " s of speech (" << FormatName(*output) << ")\n";
  return 0;
}

}  // namespace omokage
