// omokage frame ACTOR.yaml POSE [EXPR] -o OUT.png [--size WxH] [--background COLOR|IMAGE|none]
//                [--texture blend|nearest|EXPRESSION] [--threads N]
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "actor/actor_file.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "app/pose_args.h"
#include "engine/face_engine.h"
#include "util/did_you_mean.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"

namespace omokage {
namespace {

constexpr char kUsage[] =
    "usage: omokage frame ACTOR.yaml POSE [EXPR] -o OUT.png [options]\n"
    "\n"
    "One synthesized image of the actor, in the pixel frame of its photos. ACTOR.yaml may\n"
    "also be the actor's folder (its actor.yaml is read).\n"
    "\n"
    "  POSE                    --yaw DEG --pitch DEG [--roll DEG], or --sample SAMPLE.pts\n"
    "                          (a photo's points: 'omokage actor points PHOTO -o SAMPLE.pts')\n"
    "  EXPR                    --expression NAME=W[,NAME=W...] (default: the first expression)\n"
    "                          and --blink B: the eyelids, 0 open (default) .. 1 closed\n"
    "                          and --gaze YAW,PITCH: where the eyes look, degrees\n"
    "  -o, --output OUT.png    the image to write (.png or .jpg)\n"
    "  --size WxH|N            canvas size, N for N by N (default: the actor's first photo's "
    "size)\n"
    "  --background COLOR|IMAGE|none  black (default), white, grey, #RRGGBB, R,G,B, an\n"
    "                          image file (resized to the canvas), e.g. the sample photo, or\n"
    "                          none: an RGBA PNG whose alpha is the person's matte\n"
    "  --texture MODE          blend (default): every photo by weight; nearest: the single\n"
    "                          closest photo; EXPRESSION: that expression's photos only\n"
    "  --threads N             rendering threads (default: the machine's cores, at most 8)\n";

// A colour by name, #RRGGBB or R,G,B (0..255 each); nullopt when `text` is none of these.
std::optional<cv::Scalar> ParseColour(const std::string& text) {
  static const std::vector<std::pair<std::string, cv::Scalar>> kNamed = {
      {"black", {0, 0, 0}},      {"white", {255, 255, 255}}, {"grey", {128, 128, 128}},
      {"gray", {128, 128, 128}}, {"red", {0, 0, 255}},       {"green", {0, 128, 0}},
      {"blue", {255, 0, 0}}};
  for (const auto& [name, colour] : kNamed) {
    if (text == name) return colour;
  }
  unsigned r = 0, g = 0, b = 0;
  char tail = 0;
  if (text.size() == 7 && text[0] == '#' &&
      std::sscanf(text.c_str(), "#%2x%2x%2x%c", &r, &g, &b, &tail) == 3) {
    return cv::Scalar(b, g, r);
  }
  int ri = 0, gi = 0, bi = 0;
  if (std::sscanf(text.c_str(), "%d,%d,%d%c", &ri, &gi, &bi, &tail) == 3) {
    if (ri < 0 || gi < 0 || bi < 0 || ri > 255 || gi > 255 || bi > 255) {
      throw InputError("--background " + text + ": each of R,G,B must be 0..255");
    }
    return cv::Scalar(bi, gi, ri);
  }
  return std::nullopt;
}

Background ParseBackground(const std::string& text) {
  Background background;
  if (const auto colour = ParseColour(text)) {
    background.colour = *colour;
    return background;
  }
  if (!std::filesystem::is_regular_file(text)) {
    throw InputError("--background '" + text +
                     "' is neither a colour (a name, #RRGGBB or "
                     "R,G,B) nor an image file; give one of those");
  }
  background.image = ReadImageFile(text);
  if (background.image.empty()) {
    throw InputError(FileLoc{text}, "cannot read this background image; give a PNG or JPEG");
  }
  return background;
}

void SetTexture(const std::string& mode, const Actor& actor, FaceRequest& request) {
  if (mode == "blend") return;
  if (mode == "nearest") {
    request.texture = TextureMode::kNearest;
    return;
  }
  const int e = actor.ExpressionIndex(mode);
  if (e < 0) {
    std::vector<std::string> names = {"blend", "nearest"};
    names.insert(names.end(), actor.expressions.begin(), actor.expressions.end());
    throw InputError("--texture '" + mode + "' is unknown" + DidYouMeanHint(mode, names) +
                     " (one of: " + JoinedList(names) + ")");
  }
  request.texture = TextureMode::kSingleExpression;
  request.texture_expression = e;
}

// The image format comes from the name; an unknown one is refused before the work.
void CheckImageName(const std::string& path) {
  if (!OutputImageFormat(path).empty()) return;
  const std::string type = std::filesystem::path(path).extension().string();
  throw InputError("-o " + path + ": " +
                   (type.empty() ? "no image type" : "unknown image type '" + type + "'") +
                   "; end the name with .png or .jpg");
}

int Threads(const ParsedArgs& parsed) {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  const int threads = parsed.GetInt("threads").value_or(std::clamp(cores, 1, 8));
  if (threads < 1 || threads > 256)
    throw InputError("--threads wants 1..256, got " + std::to_string(threads));
  return threads;
}

}  // namespace

int RunFrame(const Args& args) {
  std::set<std::string> values = {"output", "size", "background", "texture", "threads"};
  values.insert(kPoseAndExpressionOptions.begin(), kPoseAndExpressionOptions.end());
  const ParsedArgs parsed = ParseArgs("frame", args, values, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.size() != 1) {
    throw InputError("frame needs one ACTOR.yaml or actor folder (see 'omokage frame --help')");
  }
  const auto output = parsed.Get("output");
  if (!output) throw InputError("frame needs -o OUT.png (see 'omokage frame --help')");
  CheckImageName(*output);
  FaceRequest request;
  if (const auto size = parsed.Get("size")) {
    const auto [w, h] = ParseSize("size", *size);
    request.canvas = cv::Size(w, h);
  }
  const bool matte = parsed.Get("background") == "none";
  if (matte && OutputImageFormat(*output) != ".png") {
    throw InputError("-o " + *output +
                     ": --background none makes an RGBA picture, and JPEG "
                     "has no alpha; give a .png name");
  }
  if (const auto bg = parsed.Get("background"); bg && !matte) {
    request.background = ParseBackground(*bg);
  }
  request.threads = Threads(parsed);

  const FaceEngine engine(LoadActor(ActorManifestPath(parsed.positional[0])));
  const Actor& actor = engine.actor();  // with the closed-eyes views it may have made
  SetTexture(parsed.Get("texture").value_or("blend"), actor, request);
  request.target = TargetFromArgs(parsed, engine.geometry());
  request.expression_weights = ExpressionWeightsFromArgs(parsed, actor.expressions);
  request.blink = BlinkFromArgs(parsed);
  request.gaze = GazeFromArgs(parsed);
  if (!request.gaze.isZero() && !engine.gaze_expressions().can_look()) {
    Warn(kNoGazeWarning);
  }
  if (const auto pose = PoseFromArgs(parsed); pose && FacesAwayFromCamera(*pose)) {
    Warn("the head is turned " + std::to_string(std::lround(TurnFromCamera(*pose))) +
         " degrees from the camera, so the face looks away: the image shows at most its edge; "
         "give angles within 90 degrees of the camera");
  }
  if (!matte) {
    WriteImageAtomically(*output, engine.Render(request));
    return 0;
  }
  const MattedFace face = engine.RenderMatted(request);  // over black: nothing behind
  cv::Mat bgra;
  const cv::Mat planes[] = {face.colour, face.matte};
  cv::merge(planes, 2, bgra);
  WriteImageAtomically(*output, bgra);
  return 0;
}

}  // namespace omokage
