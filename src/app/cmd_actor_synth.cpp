// omokage actor synth: the built-in synthetic actor on disk, its true views, and a
// contact sheet of both (for the README).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "actor/actor_folder.h"
#include "actor/pts_file.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "app/pose_args.h"
#include "engine/eyelids.h"
#include "synthetic/synthetic_actor.h"
#include "synthetic/truth_comparison.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"
#include "util/output_file.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage actor synth --out DIR [--size N] [--views LIST]\n"
    "       omokage actor synth --truth --yaw D --pitch D [--roll D] [--expression NAME=W,...]\n"
    "                           -o TRUTH.png [--points TRUTH.pts] [--mask MASK.png] [--size N]\n"
    "\n"
    "The built-in synthetic actor, a procedural 3D head whose true views are known.\n"
    "  --out DIR      write DIR/actor.yaml, mesh.tri and each photo's .png and .pts\n"
    "                 (DIR must be absent, empty, or hold only an earlier actor's files,\n"
    "                 which are replaced)\n"
    "  --size N       photos of N by N pixels (default 512)\n"
    "  --views LIST   the photos: comma-separated NAME:YAW:PITCH[:ROLL], degrees, e.g.\n"
    "                 neutral:-30:5,neutral:30:-5,smiling:-30:5,smiling:30:-5\n"
    "                 (default: every expression at yaw -30 pitch 5 and yaw 30 pitch -5;\n"
    "                 neutral views come first)\n"
    "  --truth        render the true view at POSE and EXPR (--blink B, --gaze YAW,PITCH\n"
    "                 too) instead\n"
    "  -o FILE.png    the true view (with --truth)\n"
    "  --points FILE  its true feature points (.pts)\n"
    "  --mask FILE    the person's matte: white where the view shows the person\n"
    "Expressions: neutral, smiling, angry, surprised, mouth_a, mouth_e, mouth_o, mouth_u,\n"
    "mouth_m, mouth_f, mouth_l, blink (the eyes closed), sad, afraid, disgusted, eyes_left,\n"
    "eyes_right, eyes_up, eyes_down (the eyes turned 15 degrees in the picture).\n";

std::string EncodePng(const cv::Mat& image) { return EncodeImage(image, ".png"); }

void CheckPngPath(const std::string& option, const std::string& path) {
  if (OutputImageFormat(path) != ".png") {
    throw InputError(option + " '" + path + "' must name a .png file");
  }
}

int RunTruth(const ParsedArgs& args, int size) {
  if (args.Has("sample")) {
    throw InputError("actor synth --truth takes angles: give --yaw/--pitch/--roll, not --sample");
  }
  const auto output = args.Get("output");
  if (!output) throw InputError("actor synth --truth needs -o TRUTH.png (see --help)");
  CheckPngPath("-o", *output);
  CheckOutputPath(*output);
  if (const auto mask = args.Get("mask")) CheckPngPath("--mask", *mask);
  // Every destination before the first is written: none or all of them appear.
  for (const char* name : {"points", "mask"}) {
    if (const auto path = args.Get(name)) CheckOutputPath(*path);
  }
  const Pose pose = *PoseFromArgs(args);
  const std::vector<std::string> names = SyntheticExpressionNames();
  Eyelids lids;  // the blink is the synthetic actor's blink expression, as drawn
  lids.blink_expression =
      static_cast<int>(std::find(names.begin(), names.end(), kBlinkExpression) - names.begin());
  GazeExpressions eyes;  // the gaze too: the eyes_* expressions turn the eyeballs exactly
  const auto index_of = [&](const char* name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  eyes.left = index_of("eyes_left"), eyes.right = index_of("eyes_right");
  eyes.up = index_of("eyes_up"), eyes.down = index_of("eyes_down");
  const Eigen::VectorXd weights = BlinkGeometryWeights(
      lids, GazeGeometryWeights(eyes, ExpressionWeightsFromArgs(args, names), GazeFromArgs(args)),
      BlinkFromArgs(args));
  ExpressionMix mix;
  for (Eigen::Index e = 0; e < weights.size(); ++e) {
    if (weights[e] != 0) mix.emplace_back(names[e], weights[e]);
  }
  if (mix.empty()) throw InputError("--expression: the weights are all zero; give e.g. neutral=1");
  const TrueView view = RenderTrueView(pose, mix, size);
  WriteOutputFile(*output, EncodePng(view.image));
  if (const auto points = args.Get("points")) SavePts(*points, view.points);
  if (const auto mask = args.Get("mask")) WriteOutputFile(*mask, EncodePng(view.mask));
  return 0;
}

cv::Mat Thumbnail(const cv::Mat& image, int side, const std::string& label) {
  cv::Mat thumb;
  cv::resize(image, thumb, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  cv::putText(thumb, label, cv::Point(4, side - 6), cv::FONT_HERSHEY_SIMPLEX, 0.36,
              cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  return thumb;
}

// Where each photo goes on the contact sheet: each expression's photos down two rows,
// in columns of their own (neutral and the eyes_* expressions have more than two).
std::vector<cv::Point> SheetCells(const Actor& actor, int* columns) {
  std::vector<cv::Point> cells;
  std::vector<int> seen(actor.expressions.size(), 0), first(actor.expressions.size(), -1);
  *columns = 0;
  for (const ActorView& v : actor.views) {
    const int nth = seen[v.expression]++;
    if (nth % 2 == 0 && nth > 0) ++*columns;  // a further column for this expression
    if (first[v.expression] < 0) first[v.expression] = (*columns)++;
    cells.emplace_back(first[v.expression] + nth / 2, nth % 2);
    *columns = std::max(*columns, first[v.expression] + nth / 2 + 1);
  }
  return cells;
}

// Hidden: the README's contact sheet. Top rows: the photos of the built-in actor (each
// expression from its two directions; neutral also tipped forward and back, the turned
// eyes also from the front); bottom row: true views at the paper's Fig. 3 grid corners
// and a few mixes.
int RunSheet(const std::string& path) {
  CheckPngPath("--sheet", path);
  constexpr int kThumb = 112;
  const Actor& actor = BuiltinSyntheticActor();
  int columns = 0;
  const std::vector<cv::Point> cells = SheetCells(actor, &columns);
  cv::Mat sheet(3 * kThumb, columns * kThumb, CV_8UC3, cv::Scalar(235, 235, 235));
  for (size_t i = 0; i < actor.views.size(); ++i) {
    const ActorView& v = actor.views[i];
    Thumbnail(v.image, kThumb, actor.expressions[v.expression])
        .copyTo(sheet(cv::Rect(cells[i].x * kThumb, cells[i].y * kThumb, kThumb, kThumb)));
  }
  const struct {
    Pose pose;
    ExpressionMix mix;
    const char* label;
  } kTruths[] = {
      {{-30, 20, 0}, {}, "y-30 p20"},
      {{0, 0, 0}, {}, "frontal"},
      {{30, -20, 0}, {}, "y30 p-20"},
      {{0, 0, 0}, {{"smiling", 1}}, "smiling"},
      {{15, 0, 0}, {{"smiling", 0.5}, {"neutral", 0.5}}, "half smile"},
      {{0, 0, 0}, {{"angry", 1}}, "angry"},
      {{-15, 10, 0}, {{"surprised", 1}}, "surprised"},
      {{20, 0, 10}, {{"mouth_a", 1}}, "A, roll 10"},
      {{0, 0, 0}, {{"mouth_o", 1}}, "O"},
      {{-45, 0, 0}, {}, "yaw -45"},
      {{0, 0, 0}, {{"mouth_f", 1}}, "F"},
      {{10, 0, 0}, {{"neutral", 0.5}, {"blink", 0.5}}, "half blink"},
      {{0, 0, 0}, {{"sad", 1}}, "sad"},
      {{10, 5, 0}, {{"afraid", 1}}, "afraid"},
      {{-10, 0, 0}, {{"disgusted", 1}}, "disgusted"},
      {{20, 0, 0}, {{"eyes_left", 1}, {"eyes_down", 0.5}, {"neutral", -0.5}}, "gaze -15,-7.5"},
      {{-20, 5, 0}, {{"eyes_right", 1.33}, {"neutral", -0.33}}, "gaze 20,0"}};
  int col = 0;
  for (const auto& t : kTruths) {
    if (col >= columns) break;
    const TrueView view = RenderTrueView(t.pose, t.mix, 512);
    Thumbnail(view.image, kThumb, t.label)
        .copyTo(sheet(cv::Rect(col++ * kThumb, 2 * kThumb, kThumb, kThumb)));
  }
  WriteOutputFile(path, EncodePng(sheet));
  return 0;
}

// The largest channel error, 8 times amplified, dark on white inside `mask`; widened by
// a pixel so that thin error lines survive the thumbnail's averaging.
cv::Mat ErrorPicture(const cv::Mat& synthesized, const cv::Mat& truth, const cv::Mat& mask) {
  cv::Mat diff, channels[3], error;
  cv::absdiff(synthesized, truth, diff);
  cv::split(diff, channels);
  cv::max(channels[0], channels[1], error);
  cv::max(error, channels[2], error);
  cv::dilate(error, error, cv::Mat());
  error.convertTo(error, CV_8U, -8, 255);
  cv::cvtColor(error, error, cv::COLOR_GRAY2BGR);
  error.setTo(cv::Scalar(235, 235, 235), mask == 0);
  return error;
}

// Hidden: docs/performance.md's picture of synthesis quality. Per column, a novel pose or mix:
// the true view, the engine's synthesis over its background (what tests/quality scores),
// and the error over the true matte and the synthesis, with its PSNR there.
int RunQualitySheet(const std::string& path) {
  CheckPngPath("--quality-sheet", path);
  constexpr int kThumb = 160;
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  const struct {
    Pose pose;
    ExpressionMix mix;
    const char* label;
  } kCases[] = {{{0, 0, 0}, {{"neutral", 1}}, "frontal"},
                {{-15, 20, 0}, {{"neutral", 1}}, "y-15 p20"},
                {{15, -20, 0}, {{"neutral", 1}}, "y15 p-20"},
                {{10, 5, 0}, {{"neutral", 0.5}, {"smiling", 0.5}}, "half smile"},
                {{0, 10, 0}, {{"smiling", 0.5}, {"angry", 0.5}}, "smile+angry"},
                {{25, 0, 0}, {{"angry", 1}}, "angry y25"}};
  const int columns = static_cast<int>(std::size(kCases));
  cv::Mat sheet(3 * kThumb, columns * kThumb, CV_8UC3, cv::Scalar(235, 235, 235));
  int col = 0;
  for (const auto& c : kCases) {
    const TruthComparison result = CompareWithTruth(actor, engine, c.pose, c.mix);
    // The whole frame: the person reaches its bottom.
    const cv::Rect face(0, 0, result.truth.image.cols, result.truth.image.rows);
    cv::Mat error =
        ErrorPicture(result.synthesized, result.truth.image, result.truth.mask | result.coverage);
    char psnr[32];
    std::snprintf(psnr, sizeof psnr, "%.1f dB", result.person_psnr);
    const cv::Mat tiles[3] = {Thumbnail(result.truth.image(face), kThumb, c.label),
                              Thumbnail(result.synthesized(face), kThumb, "omokage"),
                              Thumbnail(error(face), kThumb, psnr)};
    for (int row = 0; row < 3; ++row) {
      tiles[row].copyTo(sheet(cv::Rect(col * kThumb, row * kThumb, kThumb, kThumb)));
    }
    ++col;
  }
  WriteOutputFile(path, EncodePng(sheet));
  return 0;
}

}  // namespace

int RunActorSynth(const Args& raw) {
  std::set<std::string> values = kPoseAndExpressionOptions;
  values.insert({"out", "size", "views", "output", "points", "mask", "sheet", "quality-sheet"});
  const ParsedArgs args = ParseArgs("actor synth", raw, values, {"truth", "help"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!args.positional.empty()) {
    throw InputError("actor synth: unexpected argument '" + args.positional[0] +
                     "' (see 'omokage actor synth --help')");
  }
  const int size = args.GetInt("size").value_or(512);
  if (size < 16 || size > 4096) {
    throw InputError("--size " + std::to_string(size) + " is out of range; give 16 to 4096 pixels");
  }
  if (const auto sheet = args.Get("sheet")) return RunSheet(*sheet);
  if (const auto sheet = args.Get("quality-sheet")) return RunQualitySheet(*sheet);
  if (args.Has("truth")) {
    if (args.Has("out") || args.Has("views")) {
      throw InputError(
          "actor synth: --truth renders one view; --out and --views are for the actor");
    }
    return RunTruth(args, size);
  }
  const auto out = args.Get("out");
  if (!out) {
    throw InputError(
        "actor synth needs --out DIR (the actor) or --truth (a true view); see --help");
  }
  for (const char* name : {"output", "points", "mask", "yaw", "pitch", "roll", "expression",
                           "blink", "gaze", "sample"}) {
    if (args.Has(name)) {
      throw InputError(std::string("actor synth: --") + name + " belongs with --truth, not --out");
    }
  }
  SyntheticActorOptions options;
  options.size = size;
  if (const auto views = args.Get("views")) options.views = ParseSyntheticViews(*views);
  // An earlier actor is replaced; a folder with anything else in it is left alone.
  const bool replace = HoldsOnlyAnActor(*out);
  CheckActorFolder(*out, replace,
                   "empty it (a folder holding only an earlier actor's files is replaced)");
  const Actor actor = MakeSyntheticActor(options);
  SaveActorFolder(actor, *out, replace);
  return 0;
}

}  // namespace omokage
