// omokage check FILE.yaml: validates an actor manifest or a timeline.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <string>

#include "actor/actor_file.h"
#include "actor/file_io.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "render/check_timeline.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr const char* kActorFormat = "omokage-actor/1";
constexpr const char* kTimelineFormat = "omokage-timeline/1";

constexpr const char* kUsage =
    "usage: omokage check FILE.yaml [FILE.yaml...]\n"
    "\n"
    "Validates an actor manifest (format: omokage-actor/1) with every photo and .pts file it\n"
    "names, or a timeline (format: omokage-timeline/1) with its actor and speech. Prints one\n"
    "'ok: ...' line per file and exits 0, or prints the first error and exits 2.\n";

// The value of the file's top-level `format:` key.
std::string FormatOf(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  const std::string formats = std::string(kActorFormat) + " (an actor manifest) or " +
                              kTimelineFormat + " (a timeline)";
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(FileLoc{path, e.mark.line + 1, e.mark.column + 1},
                     "not valid YAML: " + e.msg + "; fix the syntax");
  }
  if (!root.IsMap() || !root["format"]) {
    throw InputError(FileLoc{path, 1, 1}, "missing the 'format:' key; start the file with "
                                          "'format: " + formats);
  }
  const YAML::Node format = root["format"];
  const YAML::Mark mark = format.Mark();
  const std::string value = format.IsScalar() ? format.Scalar() : "";
  if (value != kActorFormat && value != kTimelineFormat) {
    throw InputError(FileLoc{path, mark.line + 1, mark.column + 1},
                     "unknown format '" + value + "'; check reads " + formats);
  }
  return value;
}

void CheckFile(const std::string& path) {
  if (FormatOf(path) == kTimelineFormat) {
    for (const std::string& warning : CheckTimelineFile(path)) {
      Warn(path + ": " + warning);
    }
    std::printf("ok: timeline %s\n", path.c_str());
    return;
  }
  const Actor actor = LoadActor(path);
  BuildFaceGeometry(actor);
  std::printf("ok: actor %s, %zu views, %zu expressions, %d points\n", actor.name.c_str(),
              actor.views.size(), actor.expressions.size(), actor.point_count);
}

}  // namespace

int RunCheck(const Args& args) {
  const ParsedArgs parsed = ParseArgs("check", args, {}, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.empty()) {
    throw InputError("check: give a file to check, an actor manifest or a timeline (see "
                     "'omokage check --help')");
  }
  // In order, stopping at the first bad file: its error is the one line printed.
  for (const std::string& path : parsed.positional) CheckFile(path);
  return 0;
}

}  // namespace omokage
