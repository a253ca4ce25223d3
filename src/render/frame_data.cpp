#include "render/frame_data.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "actor/actor.h"
#include "render/subtitles.h"
#include "render/text_fields.h"
#include "synthetic/head_render.h"
#include "synthetic/synthetic_actor.h"
#include "util/error.h"
#include "util/file_name.h"
#include "util/output_guard.h"
#include "util/temp_file.h"

namespace omokage {
namespace {

bool IsCsv(const std::string& path) { return LowerExtension(path) == ".csv"; }

// Ten significant digits: within 1e-6 px of the engine's double for any frame up to
// 8192 pixels, and short enough for files of many frames.
std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value == 0 ? 0.0 : value);  // no "-0"
  return text;
}

// The line heard at `t` and its phoneme.
void SpeechAt(const FrameRenderer& frames, const std::vector<SubtitleCue>& spoken, double t,
              FrameData* data) {
  const SpeechTrack* track = frames.speech();
  if (track == nullptr) return;
  for (const SubtitleCue& line : spoken) {
    if (t >= line.start && t < line.end) data->speech = line.text;
  }
  const auto& phonemes = track->phonemes;
  const auto after =
      std::upper_bound(phonemes.begin(), phonemes.end(), t,
                       [](double time, const PhonemeEvent& e) { return time < e.start; });
  if (after != phonemes.begin() && t < std::prev(after)->end)
    data->phoneme = std::prev(after)->phoneme;
}

// The synthetic actor's true feature points for the frame, in output pixels: its 3D
// points at the frame's pose and expression, projected as its photos are, then framed
// as the engine frames the synthesized ones.
Eigen::MatrixX2d TruePoints(const FrameRenderer& frames, const FaceRequest& request,
                            const FrameState& state) {
  const std::vector<std::string> truth_names = SyntheticExpressionNames();
  const std::vector<std::string>& names = frames.sampler().expressions();
  // The expression as drawn: the blink is the blink expression's share.
  const Eigen::VectorXd drawn = frames.engine().GeometryWeights(request);
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(truth_names.size()));
  for (size_t i = 0; i < names.size(); ++i) {
    const auto it = std::find(truth_names.begin(), truth_names.end(), names[i]);
    if (it != truth_names.end()) weights[it - truth_names.begin()] = drawn[i];
  }
  const int size = frames.engine().actor().views.at(0).image.cols;
  Eigen::MatrixX2d points = synthetic::HeadViewPoints(state.pose, weights, size);
  points *= request.scale;
  points.rowwise() += request.offset.transpose();
  return points;
}

void WriteHeader(const FrameRenderer& frames, int first, int end, bool with_truth, bool csv,
                 std::ostream& out) {
  const VideoSettings& video = frames.timeline().video;
  const std::vector<std::string>& names = frames.sampler().expressions();
  const int count = frames.engine().geometry().point_count();
  if (csv) {
    out << "# format: " << kFrameDataFormat << ", " << video.width << "x" << video.height << " at "
        << Number(video.fps) << " fps\n";
    out << "frame,time,yaw,pitch,roll,scale,offset_x,offset_y,blink,gaze_yaw,gaze_pitch,speech,"
           "phoneme,"
           "face_x0,face_y0,face_x1,face_y1,person_x0,person_y0,person_x1,person_y1";
    for (const std::string& name : names) out << ",w_" << name;
    for (int i = 0; i < count; ++i) out << ",p" << i << "_x,p" << i << "_y,p" << i << "_shown";
    for (int i = 0; with_truth && i < count; ++i) out << ",t" << i << "_x,t" << i << "_y";
    out << "\n";
    return;
  }
  out << "{\"format\": " << JsonString(kFrameDataFormat) << ", \"width\": " << video.width
      << ", \"height\": " << video.height << ", \"fps\": " << Number(video.fps)
      << ", \"first_frame\": " << first << ", \"frames\": " << end - first
      << ", \"point_count\": " << count << ", \"expressions\": [";
  for (size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << JsonString(names[i]);
  out << "], \"truth\": " << (with_truth ? "true" : "false") << "}\n";
}

// The box around `points` where `use` holds, clipped to the `canvas`: x0, y0, x1, y1;
// empty when no such point is there or the box lies outside.
std::vector<double> ClippedBox(const Eigen::MatrixX2d& points, const std::vector<bool>& use,
                               cv::Size canvas) {
  std::vector<double> box;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!use[static_cast<size_t>(i)]) continue;
    const double x = points(i, 0), y = points(i, 1);
    if (box.empty()) box = {x, y, x, y};
    box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y)};
  }
  if (box.empty()) return box;
  box = {std::max(box[0], 0.0), std::max(box[1], 0.0), std::min<double>(box[2], canvas.width),
         std::min<double>(box[3], canvas.height)};
  if (box[0] > box[2] || box[1] > box[3]) box.clear();
  return box;
}

// The face's box and the person's (FrameData::face_box, ::person_box).
void SetBoxes(const FrameRenderer& frames, FrameData* d) {
  const cv::Size canvas(frames.timeline().video.width, frames.timeline().video.height);
  const std::vector<bool> drawn = frames.engine().PointsDrawn(d->points);
  std::vector<bool> face(drawn.size(), false);
  for (int i : FacePointsOf(frames.engine().actor())) face[static_cast<size_t>(i)] = drawn[i];
  d->face_box = ClippedBox(d->points, face, canvas);
  d->person_box = ClippedBox(d->points, drawn, canvas);
}

void WriteCsvBox(const std::vector<double>& box, std::ostream& out) {
  for (int k = 0; k < 4; ++k) out << "," << (box.empty() ? "" : Number(box[k]));
}

void WriteJsonBox(const std::vector<double>& box, std::ostream& out) {
  if (box.empty()) {
    out << "null";
    return;
  }
  out << "[" << Number(box[0]) << ", " << Number(box[1]) << ", " << Number(box[2]) << ", "
      << Number(box[3]) << "]";
}

void WriteCsvRow(const FrameData& d, std::ostream& out) {
  const Pose& p = d.state.pose;
  out << d.frame << "," << Number(d.time) << "," << Number(p.yaw) << "," << Number(p.pitch) << ","
      << Number(p.roll) << "," << Number(d.state.scale) << "," << Number(d.state.offset.x()) << ","
      << Number(d.state.offset.y()) << "," << Number(d.state.blink) << ","
      << Number(d.state.gaze.x()) << "," << Number(d.state.gaze.y()) << "," << CsvString(d.speech)
      << "," << CsvString(d.phoneme);
  WriteCsvBox(d.face_box, out);
  WriteCsvBox(d.person_box, out);
  for (Eigen::Index e = 0; e < d.state.expression_weights.size(); ++e) {
    out << "," << Number(d.state.expression_weights[e]);
  }
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
    out << "," << Number(d.points(i, 0)) << "," << Number(d.points(i, 1)) << ","
        << (d.shown[i] ? 1 : 0);
  }
  for (Eigen::Index i = 0; i < d.true_points.rows(); ++i) {
    out << "," << Number(d.true_points(i, 0)) << "," << Number(d.true_points(i, 1));
  }
  out << "\n";
}

void WritePoints(const Eigen::MatrixX2d& points, std::ostream& out) {
  out << "[";
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    out << (i ? ", [" : "[") << Number(points(i, 0)) << ", " << Number(points(i, 1)) << "]";
  }
  out << "]";
}

void WriteJsonRow(const FrameData& d, const std::vector<std::string>& names, std::ostream& out) {
  const Pose& p = d.state.pose;
  out << "{\"frame\": " << d.frame << ", \"time\": " << Number(d.time)
      << ", \"yaw\": " << Number(p.yaw) << ", \"pitch\": " << Number(p.pitch)
      << ", \"roll\": " << Number(p.roll) << ", \"expression\": {";
  for (size_t e = 0; e < names.size(); ++e) {
    out << (e ? ", " : "") << JsonString(names[e]) << ": "
        << Number(d.state.expression_weights[static_cast<Eigen::Index>(e)]);
  }
  out << "}, \"blink\": " << Number(d.state.blink) << ", \"gaze\": [" << Number(d.state.gaze.x())
      << ", " << Number(d.state.gaze.y()) << "], \"scale\": " << Number(d.state.scale)
      << ", \"offset\": [" << Number(d.state.offset.x()) << ", " << Number(d.state.offset.y())
      << "], \"speech\": " << JsonString(d.speech) << ", \"phoneme\": " << JsonString(d.phoneme)
      << ", \"face_box\": ";
  WriteJsonBox(d.face_box, out);
  out << ", \"person_box\": ";
  WriteJsonBox(d.person_box, out);
  out << ", \"points\": ";
  WritePoints(d.points, out);
  out << ", \"shown\": [";
  for (size_t i = 0; i < d.shown.size(); ++i) out << (i ? ", " : "") << (d.shown[i] ? 1 : 0);
  out << "]";
  if (d.true_points.rows() > 0) {
    out << ", \"true_points\": ";
    WritePoints(d.true_points, out);
  }
  out << "}\n";
}

}  // namespace

bool IsFrameDataFileName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".jsonl" || ext == ".csv";
}

FrameData FrameDataAt(const FrameRenderer& frames, int frame, bool with_truth,
                      const std::vector<SubtitleCue>& spoken) {
  if (with_truth && frames.timeline().actor != "builtin:synthetic") {
    throw InputError(frames.timeline().actor_loc,
                     "true points exist only for the built-in synthetic actor "
                     "(actor: builtin:synthetic); leave out --truth");
  }
  FrameData d;
  d.frame = frame;
  d.time = frames.timeline().FrameTime(frame);
  d.state = frames.StateAt(frame);
  const FaceRequest request = frames.RequestAt(frame, 1);
  d.points = frames.engine().Points(request);
  d.shown = frames.engine().PointsShown(request, d.points);
  SetBoxes(frames, &d);
  SpeechAt(frames, spoken, d.time, &d);
  if (with_truth) d.true_points = TruePoints(frames, request, d.state);
  return d;
}

void WriteFrameData(const FrameRenderer& frames, int first, int end, const std::string& path,
                    bool with_truth) {
  if (!IsFrameDataFileName(path)) {
    throw InputError("--data " + path + ": give a name ending in .jsonl (JSON Lines) or .csv");
  }
  CheckNotAnInput(path);
  const bool csv = IsCsv(path);
  const bool special = IsSpecialFile(path);
  const std::string target = RenameTarget(path);
  const std::filesystem::path destination(target);
  const std::string dir =
      destination.has_parent_path() ? destination.parent_path().string() : std::string(".");
  const std::string written = special ? path : CreateTempFile(dir, destination.filename().string());
  try {
    std::ofstream out(written, std::ios::binary | std::ios::trunc);
    WriteHeader(frames, first, end, with_truth, csv, out);
    const std::vector<SubtitleCue> spoken = SpokenLines(frames);  // once, not per frame
    for (int frame = first; frame < end; ++frame) {
      const FrameData d = FrameDataAt(frames, frame, with_truth, spoken);
      if (csv) {
        WriteCsvRow(d, out);
      } else {
        WriteJsonRow(d, frames.sampler().expressions(), out);
      }
    }
    out.flush();
    if (!out) throw Failure("cannot write " + path + " (disk full?)");
  } catch (...) {
    if (!special) RemoveTempFile(written);
    throw;
  }
  if (special) return;
  std::error_code ec;
  std::filesystem::rename(written, target, ec);
  if (ec) {
    RemoveTempFile(written);
    throw Failure("cannot write " + path + ": " + ec.message());
  }
  ForgetTempFile(written);
}

}  // namespace omokage
