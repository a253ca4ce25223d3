// omokage actor sheet DIR -o SHEET.png: every photo of an actor with its points, their
// indices and the mesh, for review.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "actor/actor_file.h"
#include "util/file_io.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "landmarks/review_sheet.h"
#include "util/error.h"
#include "util/image_file.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage actor sheet DIR|ACTOR.yaml -o SHEET.png [--tile PIXELS]\n"
    "\n"
    "Draws every photo of the actor with its feature points and their indices (yellow;\n"
    "representative points ringed in red), and the mesh (green; triangles that face away\n"
    "in that photo in red). To correct a point, edit its row in the photo's .pts file:\n"
    "row k (counting from 0 after the '{') is point k.\n"
    "\n"
    "  -o, --output FILE   the sheet to write (PNG)\n"
    "  --tile PIXELS       size each photo is scaled to (default 640)\n";

}  // namespace

int RunActorSheet(const Args& args) {
  const ParsedArgs parsed = ParseArgs("actor sheet", args, {"output", "tile"}, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.size() != 1) {
    throw InputError("actor sheet: give one actor folder or manifest (see 'omokage actor sheet "
                     "--help')");
  }
  const auto output = parsed.Get("output");
  if (!output) throw InputError("actor sheet: -o SHEET.png is missing");
  if (OutputImageFormat(*output) != ".png") {
    throw InputError("actor sheet: -o wants a .png file name, got '" + *output + "'");
  }
  SheetOptions options;
  if (auto tile = parsed.GetInt("tile")) {
    if (*tile < 64 || *tile > 4096) throw InputError("--tile wants 64..4096 pixels");
    options.tile = *tile;
  }
  const Actor actor = LoadActor(ActorManifestPath(parsed.positional[0]));
  const cv::Mat sheet = DrawReviewSheet(actor, options);
  WriteOutputFile(*output, EncodeImage(sheet, ".png"));
  std::cerr << "omokage: wrote " << *output << ": " << actor.views.size() << " photos, "
            << sheet.cols << "x" << sheet.rows << "\n";
  return 0;
}

}  // namespace omokage
