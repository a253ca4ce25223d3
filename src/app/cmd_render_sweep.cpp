// omokage render SWEEP.yaml [-o DIR/%03d.mp4] [--data DIR/%03d.jsonl] [--manifest FILE]
//                [--jobs N] [--variation K] [--manifest-only] ...: every variation of a
// sweep (docs/sweeps.md) to its own video and data file, and a manifest of them all.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/render_options.h"
#include "render/render_sweep.h"
#include "render/sweep_manifest.h"
#include "timeline/output_name.h"
#include "timeline/sweep.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/file_name.h"
#include "util/interrupt.h"
#include "util/output_file.h"
#include "util/output_guard.h"
#include "video/output_folder.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

// Videos at once: each already uses every core for its frames and its encoder; a few
// overlap one video's start and end with another's frames. The temporary files of the
// outputs in progress must fit the interrupt handlers' slots (util/interrupt.h).
constexpr int kMaxJobs = 8;

int Digits(int n) { return static_cast<int>(std::to_string(n).size()); }

// A numbered name's pattern; `what` names the option or key in messages.
FramePattern NumberedName(const std::string& name, const std::string& what,
                          const std::vector<std::string>& extensions) {
  const std::optional<FramePattern> pattern = ParseNumberedName(name);
  if (!pattern) {
    throw InputError(what + " '" + name + "': a sweep writes one file per variation, so the " +
                     "name needs its number, e.g. clips/%03d" + extensions.front());
  }
  const std::string ext = LowerExtension(pattern->FileName(0));
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string kinds;
    for (const auto& e : extensions) kinds += (kinds.empty() ? "" : ", ") + e;
    throw InputError(what + " '" + name + "' must end in " + kinds);
  }
  return *pattern;
}

// -o, else the sweep's `output:`, else a folder named as the timeline beside it.
FramePattern VideoPattern(const ParsedArgs& args, const Sweep& sweep) {
  std::string name = args.Get("output").value_or(sweep.output);
  if (name.empty()) {
    const fs::path file(sweep.file);
    name = (file.parent_path() / file.stem() /
            ("%0" + std::to_string(std::max(3, Digits(sweep.count - 1))) + "d.mp4"))
               .string();
  }
  return NumberedName(name, "-o", {".mp4", ".mov", ".webm"});
}

// --data, else the sweep's `data:`, else the videos' names as .jsonl.
FramePattern DataPattern(const ParsedArgs& args, const Sweep& sweep, const FramePattern& video) {
  if (const auto data = args.Get("data")) return NumberedName(*data, "--data", {".jsonl", ".csv"});
  if (!sweep.data.empty()) return NumberedName(sweep.data, "data", {".jsonl", ".csv"});
  FramePattern data = video;
  const size_t dot = data.suffix.rfind('.');
  data.suffix = data.suffix.substr(0, dot) + ".jsonl";
  return data;
}

// --manifest, else the sweep's `manifest:`, else manifest.jsonl beside the videos.
std::string ManifestPath(const ParsedArgs& args, const Sweep& sweep, const FramePattern& video) {
  const std::string path =
      args.Get("manifest")
          .value_or(!sweep.manifest.empty() ? sweep.manifest
                                            : (fs::path(video.folder) / "manifest.jsonl").string());
  const std::string ext = LowerExtension(path);
  if (ext != ".jsonl" && ext != ".csv") {
    throw InputError(FileLoc{path},
                     "--manifest writes JSON Lines or CSV; give a name ending "
                     "in .jsonl or .csv");
  }
  return path;
}

int JobsOf(const ParsedArgs& args) {
  const int jobs = args.GetInt("jobs").value_or(1);
  if (jobs < 1 || jobs > kMaxJobs) {
    throw InputError("--jobs wants 1.." + std::to_string(kMaxJobs) +
                     " (videos rendered at once), got " + std::to_string(jobs));
  }
  return jobs;
}

// The variations to render: all, or the one --variation names.
std::vector<int> Selected(const ParsedArgs& args, const Sweep& sweep) {
  std::vector<int> indices;
  if (const auto variation = args.GetInt("variation")) {
    if (*variation < 0 || *variation >= sweep.count) {
      throw InputError("--variation " + std::to_string(*variation) + " is not one of the sweep's " +
                       std::to_string(sweep.count) + " variations; give 0.." +
                       std::to_string(sweep.count - 1));
    }
    indices.push_back(*variation);
  } else {
    for (int k = 0; k < sweep.count; ++k) indices.push_back(k);
  }
  return indices;
}

// Options of a single render that a sweep has no use for.
void CheckNoSingleVideoOptions(const ParsedArgs& args) {
  if (args.Get("frames")) {
    throw InputError(
        "--frames cuts one video; a sweep renders whole variations (one of "
        "them with --variation K)");
  }
  if (args.Get("subtitles")) {
    throw InputError(
        "--subtitles writes one file; a sweep's videos carry their lines as a "
        "subtitle track (MP4), and its data files the line of every frame");
  }
}

// --truth exists for the built-in synthetic actor only.
void CheckTruth(bool truth, const std::vector<Variation>& variations) {
  if (!truth) return;
  for (const Variation& v : variations) {
    if (v.timeline.actor != "builtin:synthetic") {
      throw InputError(v.timeline.actor_loc,
                       "--truth: true points exist only for the built-in synthetic actor "
                       "(actor: builtin:synthetic); leave out --truth");
    }
  }
}

// A folder the outputs go to: made when absent (its parent must exist).
void MakeFolder(const std::string& folder) {
  std::error_code ec;
  fs::create_directory(folder, ec);
  if (ec) throw Failure("cannot make the folder " + folder + ": " + ec.message());
}

}  // namespace

int RunRenderSweep(const ParsedArgs& args) {
  const std::string& file = args.positional[0];
  CheckNoSingleVideoOptions(args);
  const Sweep sweep = LoadSweep(file);
  const FramePattern video = VideoPattern(args, sweep);
  const FramePattern data = DataPattern(args, sweep, video);
  const std::string manifest = ManifestPath(args, sweep, video);
  const int jobs = JobsOf(args);
  const bool manifest_only = args.Has("manifest-only");
  const bool one_variation = args.Get("variation").has_value();
  if (manifest_only && one_variation) {
    throw InputError(
        "--manifest-only writes the manifest of all variations and renders "
        "none; leave out --variation");
  }
  std::optional<int> threads = args.GetInt("threads");
  if (threads && (*threads < 1 || *threads > 256)) {
    throw InputError("--threads wants 1..256, got " + std::to_string(*threads));
  }
  InstallInterruptHandlers();
  // Every variation is read before anything is written: a value the timeline refuses
  // stops the sweep here, at the list item or range it came from.
  std::vector<Variation> variations;
  for (int k : Selected(args, sweep)) variations.push_back(MakeVariation(sweep, k));
  CheckTruth(args.Has("truth"), variations);
  std::vector<SweepItem> items;
  std::vector<ManifestRow> rows;
  for (const Variation& v : variations) {
    SweepItem item;
    item.variation = &v;
    item.job.output = video.Path(v.index);
    item.job.kind = KindOfOutput(item.job.output);
    item.job.encoder = EncoderFor(v.timeline, args);
    item.job.threads = threads.value_or(0);
    item.data = data.Path(v.index);
    CheckNotAnInput(item.job.output);
    CheckNotAnInput(item.data);
    rows.push_back({&v, item.job.output, item.data});
    items.push_back(std::move(item));
  }
  const std::string manifest_folder = fs::path(manifest).parent_path().string();
  for (const std::string& folder : {video.folder, data.folder, manifest_folder}) {
    if (!folder.empty()) CheckOutputFolder(folder);
  }
  CheckNotAnInput(manifest);
  EngineCache engines;
  int status = 0;
  if (!manifest_only) {
    CheckSweepItems(items, engines);
    CheckMemoryFits(items.front().job, file, std::min<int>(jobs, int(items.size())));
    MakeFolder(video.folder);
    MakeFolder(data.folder);
    SweepRun run;
    run.jobs = jobs;
    run.truth = args.Has("truth");
    run.quiet = args.Has("quiet");
    status = RenderSweep(items, run, engines);
    if (status != 0 && !run.quiet) {
      std::fprintf(stderr,
                   "\nomokage: interrupted; the variations finished are written, the "
                   "one in progress and the manifest are not\n");
    }
  }
  if (status == 0 && !one_variation) {
    if (!manifest_folder.empty()) MakeFolder(manifest_folder);
    const bool csv = LowerExtension(manifest) == ".csv";
    const std::string folder = manifest_folder.empty() ? "." : manifest_folder;
    WriteFileAtomically(manifest, FormatManifest(sweep, rows, csv, folder));
  }
  return status;
}

}  // namespace omokage
