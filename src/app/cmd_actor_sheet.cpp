// omokage actor sheet DIR -o SHEET.png: every photo of an actor with its points, their
// indices and the mesh, for review; below them the actor as it is drawn, turned.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "actor/actor_file.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "engine/face_engine.h"
#include "landmarks/review_sheet.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage actor sheet DIR|ACTOR.yaml -o SHEET.png [--tile PIXELS]\n"
    "\n"
    "Draws every photo of the actor with its feature points and their indices (yellow;\n"
    "representative points ringed in red), and the mesh (green; triangles that face away\n"
    "in that photo in red). To correct a point, edit its row in the photo's .pts file:\n"
    "row k (counting from 0 after the '{') is point k. Below the photos, the actor as\n"
    "frames draw it, turned to each of --turns, over grey.\n"
    "\n"
    "  -o, --output FILE   the sheet to write (PNG)\n"
    "  --tile PIXELS       size each photo is scaled to (default 640)\n"
    "  --turns YAW,...     yaws of the row of drawn views, degrees within +-90 (default\n"
    "                      -30,-15,0,15,30; 'none' for no row)\n";

std::vector<double> ParseTurns(const std::string& text) {
  if (text == "none") return {};
  return ParseNumberList("turns", text, -90, 90, 12, "-30,0,30 (or 'none')");
}

// The actor drawn at each yaw (pitch 0, its first expression) over grey, side by side,
// `width` wide in all, each labelled with its yaw.
cv::Mat TurnedViews(const Actor& actor, const std::vector<double>& turns, int width) {
  const FaceEngine engine(actor);
  FaceRequest request;
  request.expression_weights = Eigen::VectorXd::Unit(engine.geometry().expression_count(), 0);
  request.background.colour = cv::Scalar::all(128);
  const int tile = width / static_cast<int>(turns.size());
  std::vector<cv::Mat> row;
  for (double yaw : turns) {
    request.target = engine.geometry().TargetFromPose({yaw, 0, 0});
    const cv::Mat frame = engine.Render(request);
    cv::Mat shown;
    cv::resize(frame, shown, cv::Size(tile, std::max(1, frame.rows * tile / frame.cols)), 0, 0,
               cv::INTER_AREA);
    char label[32];
    std::snprintf(label, sizeof label, "yaw %g", yaw);
    cv::putText(shown, label, cv::Point(8, 24), cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar::all(255),
                2, cv::LINE_AA);
    row.push_back(shown);
  }
  cv::Mat out;
  cv::hconcat(row, out);
  return out;
}

// `views` under `sheet`, on the sheet's dark ground, as wide as it.
cv::Mat Below(const cv::Mat& sheet, const cv::Mat& views) {
  cv::Mat out(sheet.rows + views.rows, sheet.cols, CV_8UC3, sheet.at<cv::Vec3b>(0, 0));
  sheet.copyTo(out(cv::Rect(0, 0, sheet.cols, sheet.rows)));
  views.copyTo(out(cv::Rect(0, sheet.rows, views.cols, views.rows)));
  return out;
}

}  // namespace

int RunActorSheet(const Args& args) {
  const ParsedArgs parsed = ParseArgs("actor sheet", args, {"output", "tile", "turns"}, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.size() != 1) {
    throw InputError(
        "actor sheet: give one actor folder or manifest (see 'omokage actor sheet "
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
  const std::vector<double> turns = ParseTurns(parsed.Get("turns").value_or("-30,-15,0,15,30"));
  const Actor actor = LoadActor(ActorManifestPath(parsed.positional[0]));
  cv::Mat sheet = DrawReviewSheet(actor, options);
  if (!turns.empty()) sheet = Below(sheet, TurnedViews(actor, turns, sheet.cols));
  WriteOutputFile(*output, EncodeImage(sheet, ".png"));
  std::cerr << "omokage: wrote " << *output << ": " << actor.views.size() << " photos, "
            << sheet.cols << "x" << sheet.rows << "\n";
  return 0;
}

}  // namespace omokage
