// omokage actor build PHOTO[:EXPRESSION]... -o DIR: an actor from photos, with feature
// points found automatically (or read from .pts files beside the photos).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "actor/actor_folder.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "landmarks/actor_builder.h"
#include "landmarks/review_sheet.h"
#include "util/error.h"
#include "util/image_file.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage actor build PHOTO[:EXPRESSION]... -o DIR [options]\n"
    "\n"
    "Makes an actor from photos of one person: finds the face and its 68 feature points\n"
    "(dlib), adds a forehead arc so the head is not cut at the brows and the person's\n"
    "outline (hair, neck, shoulders) traced on a matte of the photo, builds the mesh and\n"
    "the representative points with a 3D reference, and writes DIR/actor.yaml, the photos\n"
    "(PNG), their .pts files and mesh.tri. Every expression needs two or more photos from\n"
    "different directions. A photo with a .pts of the same name beside it uses those\n"
    "points as they are (68 points get the forehead arc and the outline too, 83 the\n"
    "outline). Review the result with\n"
    "'omokage actor sheet DIR -o SHEET.png'; correct a point by editing its .pts row.\n"
    "\n"
    "  PHOTO:EXPRESSION    the photo shows that expression (default: --expression)\n"
    "  --expression NAME   expression of photos without one (default: neutral)\n"
    "  -o, --output DIR    the actor folder to write (absent or empty, or use --force)\n"
    "  --force             replace DIR when it exists\n"
    "  --name NAME         the actor's name (default: DIR's name)\n"
    "  --mesh FILE         use this mesh file (one 'a b c' per line) instead of Delaunay\n"
    "  --stable I,J,...    representative points (default for 68 points: the nose 27,30,31,33,35\n"
    "                      and the eye corners 36,39,42,45)\n"
    "  --mattes            keep each photo's traced matte (NAME.matte.png, white on the person)\n"
    "                      and cut the photos' backgrounds out with it in every frame; check\n"
    "                      them first: where a matte misses the person, frames miss it too\n"
    "  --model FILE        dlib shape model (default: "
    "/usr/share/dlib/"
    "shape_predictor_68_face_landmarks.dat)\n";

bool IsName(const std::string& text) {
  if (text.empty()) return false;
  for (unsigned char c : text) {
    if (!std::isalnum(c) && c != '_' && c != '-') return false;
  }
  return true;
}

// "photo.png:smiling" -> {photo.png, smiling}; a path that exists as given wins.
PhotoInput ParsePhoto(const std::string& arg, const std::string& default_expression) {
  const size_t colon = arg.rfind(':');
  std::error_code ec;
  if (colon == std::string::npos || std::filesystem::exists(arg, ec)) {
    return {arg, default_expression};
  }
  const std::string expression = arg.substr(colon + 1);
  if (!IsName(expression)) {
    throw InputError("actor build: '" + expression + "' in '" + arg +
                     "' is not an expression "
                     "name; use letters, digits, '-' and '_', as in photo.png:smiling");
  }
  return {arg.substr(0, colon), expression};
}

std::vector<int> ParseStable(const std::string& text) {
  std::vector<int> stable;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const long value = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || value < 0 || value > 1000000) {
      throw InputError("--stable wants point indices like 36,39,42,45,30,8; got '" + text + "'");
    }
    stable.push_back(static_cast<int>(value));
  }
  return stable;
}

void PrintLog(const BuildLog& log) {
  for (const std::string& line : log.lines) std::cerr << "omokage: " << line << "\n";
  for (const std::string& line : log.warnings) Warn(line);
}

// A refused build still leaves what it found where the user can correct it: the photos,
// their .pts, the mesh and the review sheet in DIR (no actor.yaml). The error then says
// which file to edit and how to build again.
InputError RefusedWithDraft(const InputError& refusal, const Actor& draft,
                            const std::filesystem::path& dir, bool force) {
  std::string edit = "the photos' .pts";
  for (const ActorView& view : draft.views) {
    if (!refusal.loc().file.empty() && std::filesystem::path(refusal.loc().file).stem() ==
                                           std::filesystem::path(view.image_file).stem()) {
      edit = (dir / view.points_file).string();
    }
  }
  std::string rebuild;
  for (size_t v = 0; v < draft.views.size(); ++v) {
    rebuild += " " + (dir / draft.views[v].image_file).string() + ":" +
               draft.expressions.at(draft.views[v].expression);
  }
  const std::string reason = refusal.loc().ToString().empty()
                                 ? refusal.detail()
                                 : refusal.loc().ToString() + ": " + refusal.detail();
  try {
    SaveDraftFolder(draft, EncodeImage(DrawReviewSheet(draft), ".png"), reason, dir.string(),
                    force);
  } catch (const std::exception&) {
    return refusal;  // the folder cannot take the draft: the refusal alone
  }
  return InputError(refusal.loc(), refusal.detail() +
                                       " (no actor written; the photos, their points "
                                       "and " +
                                       kDraftSheet + " are in " + dir.string() + ": correct " +
                                       edit + ", then build from them into another folder:" +
                                       " omokage actor build" + rebuild + " -o NEW_DIR)");
}

}  // namespace

int RunActorBuild(const Args& args) {
  const ParsedArgs parsed =
      ParseArgs("actor build", args, {"output", "expression", "name", "mesh", "stable", "model"},
                {"help", "force", "mattes"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const auto output = parsed.Get("output");
  if (!output)
    throw InputError("actor build: -o DIR is missing (see 'omokage actor build --help')");
  if (parsed.positional.size() < 2) {
    throw InputError("actor build: give two or more photos (see 'omokage actor build --help')");
  }
  const std::string expression = parsed.Get("expression").value_or("neutral");
  if (!IsName(expression)) {
    throw InputError("--expression wants a name of letters, digits, '-' and '_'; got '" +
                     expression + "'");
  }
  const bool force = parsed.Has("force");
  CheckActorFolder(*output, force);  // before the slow part
  std::vector<PhotoInput> photos;
  for (const std::string& arg : parsed.positional) photos.push_back(ParsePhoto(arg, expression));
  BuildOptions options;
  std::filesystem::path dir(*output);
  if (dir.filename().empty()) dir = dir.parent_path();
  options.name = parsed.Get("name").value_or(dir.filename().string());
  if (auto model = parsed.Get("model")) options.model_path = *model;
  options.mesh_file = parsed.Get("mesh");
  if (auto stable = parsed.Get("stable")) options.stable = ParseStable(*stable);
  options.keep_mattes = parsed.Has("mattes");
  std::vector<std::string> inputs;
  for (const PhotoInput& photo : photos) inputs.push_back(photo.path);
  if (options.mesh_file) inputs.push_back(*options.mesh_file);
  CheckNotInside(*output, inputs);
  BuildLog log;
  Actor draft;
  try {
    const Actor actor = BuildActorFromPhotos(photos, options, &log, &draft);
    PrintLog(log);
    SaveActorFolder(actor, *output, force);
    std::cerr << "omokage: wrote " << (dir / "actor.yaml").string() << ": " << actor.views.size()
              << " photos, " << actor.point_count << " points, " << actor.triangles.size()
              << " triangles\n";
  } catch (const InputError& e) {
    if (draft.views.empty()) throw;
    throw RefusedWithDraft(e, draft, dir, force);
  }
  return 0;
}
}  // namespace omokage
