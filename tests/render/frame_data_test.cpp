// `render --data`: what every frame shows, as the engine drew it, written as CSV and
// JSON Lines; on the synthetic actor against the true projections of its 3D points.
#include "render/frame_data.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "render/subtitles.h"
#include "render_cli.h"
#include "synthetic/head_model.h"
#include "synthetic/head_render.h"
#include "synthetic/synthetic_actor.h"
#include "timeline/timeline.h"

namespace omokage {
namespace {

using testing::Lines;
using FrameDataCli = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

const char kTurning[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 256, height: 192, fps: 10, preset: veryfast}
duration: 1.1
keyframes:
  - {time: 0, yaw: -35, pitch: 10, expression: {neutral: 1}, blink: 0}
  - {time: 1.1, yaw: 35, pitch: -15, roll: 5, expression: {smiling: 0.5, surprised: 0.5}, scale: 1.3, offset: [10, -6], blink: 0.6}
speech:
  - {time: 0.2, text: "Say \"hello\", world.", voice: en}
)";

// CSV fields, with "quoted, fields" and "" for a quote.
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

int Column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST_F(FrameDataCli, CsvRowsAreTheEnginesPointsAndTheTruth) {
  const std::string timeline_path = Write("t.yaml", kTurning);
  const CommandResult r = RunOmokage("render " + timeline_path + " -o " + Path("t.mp4") +
                                     " --data " + Path("t.csv") + " --truth --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = Lines(Path("t.csv"));
  ASSERT_EQ(lines.size(), 2u + 11u);  // comment, header, 11 frames
  EXPECT_EQ(lines[0].rfind(std::string("# format: ") + kFrameDataFormat, 0), 0u) << lines[0];
  const std::vector<std::string> header = CsvFields(lines[1]);

  const Timeline timeline = LoadTimeline(timeline_path);
  const FrameRenderer frames(timeline);
  const int points = frames.engine().geometry().point_count();
  int shown_total = 0, hidden_total = 0;
  double worst_truth = 0;
  bool spoke = false;
  for (int frame = 0; frame < 11; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const std::vector<std::string> row = CsvFields(lines[2 + frame]);
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(std::stoi(row[Column(header, "frame")]), frame);
    const FrameState state = frames.StateAt(frame);
    EXPECT_NEAR(std::stod(row[Column(header, "yaw")]), state.pose.yaw,
                1e-7);  // ten significant digits
    EXPECT_NEAR(std::stod(row[Column(header, "w_smiling")]), state.expression_weights[1], 1e-7);
    const FaceRequest request = frames.RequestAt(frame, 1);
    const Eigen::MatrixX2d engine = frames.engine().Points(request);
    EXPECT_NEAR(std::stod(row[Column(header, "blink")]), state.blink, 1e-7);
    // The blink is drawn as the blink expression's share of the weights.
    const Eigen::MatrixX2d truth =
        synthetic::HeadViewPoints(state.pose, frames.engine().GeometryWeights(request), 512) *
            request.scale +
        request.offset.transpose().replicate(points, 1);
    for (int i = 0; i < points; ++i) {
      const std::string p = "p" + std::to_string(i);
      const double x = std::stod(row[Column(header, p + "_x")]);
      const double y = std::stod(row[Column(header, p + "_y")]);
      EXPECT_NEAR(x, engine(i, 0), 1e-6);
      EXPECT_NEAR(y, engine(i, 1), 1e-6);
      const bool shown = row[Column(header, p + "_shown")] == "1";
      (shown ? shown_total : hidden_total) += 1;
      const std::string t = "t" + std::to_string(i);
      EXPECT_NEAR(std::stod(row[Column(header, t + "_x")]), truth(i, 0), 1e-6);
      if (shown) {
        worst_truth = std::max(worst_truth, std::hypot(x - truth(i, 0), y - truth(i, 1)));
      }
    }
    // The boxes are FrameDataAt's, face then person.
    const FrameData data = FrameDataAt(frames, frame, true, SpokenLines(frames));
    for (int k = 0; k < 4; ++k) {
      const char* corner[] = {"x0", "y0", "x1", "y1"};
      EXPECT_NEAR(std::stod(row[Column(header, std::string("face_") + corner[k])]),
                  data.face_box.at(k), 1e-6);
      EXPECT_NEAR(std::stod(row[Column(header, std::string("person_") + corner[k])]),
                  data.person_box.at(k), 1e-6);
    }
    spoke |= !row[Column(header, "speech")].empty();
    if (!row[Column(header, "speech")].empty()) {
      EXPECT_EQ(row[Column(header, "speech")], "Say \"hello\", world.");
    }
  }
  EXPECT_TRUE(spoke);
  EXPECT_LE(worst_truth, 0.5);              // the synthesized points where the truth is
  EXPECT_GT(hidden_total, 0);               // at 35 degrees some points turn away
  EXPECT_GT(shown_total, 11 * points / 3);  // the rings round the head are mostly behind it
}

// The box of the points `use` picks, clipped to width by height; empty when none.
std::vector<double> BoxOf(const Eigen::MatrixX2d& points, int first, int end, int width,
                          int height) {
  const Eigen::MatrixX2d p = points.middleRows(first, end - first);
  const Eigen::RowVector2d lo = p.colwise().minCoeff(), hi = p.colwise().maxCoeff();
  return {std::max(lo.x(), 0.0), std::max(lo.y(), 0.0), std::min<double>(hi.x(), width),
          std::min<double>(hi.y(), height)};
}

TEST(FrameDataBoxes, TheFaceBoxIsTheTrueFacesAndLiesInThePersonBox) {
  const char kFramedOut[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 256, height: 192, fps: 10, preset: veryfast}
duration: 2
keyframes:
  - {time: 0, yaw: -40, pitch: 20, expression: {neutral: 1}}
  - {time: 1, yaw: 40, pitch: -20, expression: {smiling: 1}, scale: 1.4, offset: [30, 20]}
  - {time: 2, yaw: 0, expression: {neutral: 1}, offset: [2000, 0]}
)";
  const std::string path = ::testing::TempDir() + "/boxes.yaml";
  std::ofstream(path) << kFramedOut;
  const Timeline timeline = LoadTimeline(path);
  const FrameRenderer frames(timeline);
  const std::vector<SubtitleCue> spoken = SpokenLines(frames);
  double worst_face = 0;
  int empty = 0;
  for (int frame = 0; frame <= 20; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const FrameData d = FrameDataAt(frames, frame, true, spoken);
    if (d.face_box.empty()) {  // framed out of the picture; the shoulders may still show
      ++empty;
      continue;
    }
    ASSERT_EQ(d.person_box.size(), 4u);
    EXPECT_LE(d.person_box[0], d.face_box[0]);
    EXPECT_LE(d.person_box[1], d.face_box[1]);
    EXPECT_GE(d.person_box[2], d.face_box[2]);
    EXPECT_GE(d.person_box[3], d.face_box[3]);
    // The person reaches well past the face: hair, ears, neck and shoulders.
    EXPECT_GT((d.person_box[2] - d.person_box[0]) * (d.person_box[3] - d.person_box[1]),
              1.2 * (d.face_box[2] - d.face_box[0]) * (d.face_box[3] - d.face_box[1]));
    const std::vector<double> truth = BoxOf(d.true_points, 0, synthetic::kFacePoints, 256, 192);
    for (int k = 0; k < 4; ++k)
      worst_face = std::max(worst_face, std::abs(d.face_box[k] - truth[k]));
  }
  std::printf("face box against the true face points' box: worst %.3f px\n", worst_face);
  EXPECT_LE(worst_face, 1.0);
  EXPECT_GT(empty, 0);  // the last frames are framed out
  EXPECT_TRUE(FrameDataAt(frames, 20, false, spoken).person_box.empty());  // wholly
}

TEST_F(FrameDataCli, JsonLinesHaveAHeaderAndOneObjectPerFrameAndPiecesMatchTheWhole) {
  const std::string timeline = Write("t.yaml", kTurning);
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("a.mp4") + " --data " +
                       Path("a.jsonl") + " --quiet")
                .status,
            0);
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("b.mp4") + " --frames 4:7 --data " +
                       Path("b.jsonl") + " --quiet")
                .status,
            0);
  const std::vector<std::string> whole = Lines(Path("a.jsonl")), piece = Lines(Path("b.jsonl"));
  ASSERT_EQ(whole.size(), 12u);
  ASSERT_EQ(piece.size(), 4u);
  EXPECT_NE(whole[0].find(std::string("\"format\": \"") + kFrameDataFormat + "\""),
            std::string::npos)
      << whole[0];
  EXPECT_NE(whole[0].find("\"first_frame\": 0, \"frames\": 11"), std::string::npos) << whole[0];
  EXPECT_NE(piece[0].find("\"first_frame\": 4, \"frames\": 3"), std::string::npos) << piece[0];
  for (int k = 0; k < 3; ++k) EXPECT_EQ(piece[1 + k], whole[1 + 4 + k]);
  for (size_t i = 1; i < whole.size(); ++i) {
    EXPECT_EQ(whole[i].rfind("{\"frame\": " + std::to_string(i - 1) + ", ", 0), 0u);
    EXPECT_EQ(whole[i].back(), '}');
    EXPECT_EQ(whole[i].find("true_points"), std::string::npos);  // no --truth
  }
  // The quote inside the spoken text is escaped.
  EXPECT_NE(whole[5].find(R"("speech": "Say \"hello\", world.")"), std::string::npos) << whole[5];
}

TEST_F(FrameDataCli, BadRequestsExitWith2BeforeRendering) {
  const std::string timeline = Write("t.yaml", kTurning);
  ASSERT_EQ(RunOmokage("actor synth --out " + Path("actor")).status, 0);
  const std::string folder_actor = Write(
      "f.yaml",
      std::string(kTurning).replace(std::string(kTurning).find("builtin:synthetic"), 17, "actor"));
  std::filesystem::create_symlink(Path("v.mp4"), Path("d.csv"));  // d.csv would be the video
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {timeline + " -o " + Path("v.mp4") + " --data " + Path("d.txt"),
       "give a name ending in .jsonl or .csv"},
      {timeline + " -o " + Path("v.mp4") + " --truth", "give --data too"},
      {folder_actor + " -o " + Path("v.mp4") + " --data " + Path("e.csv") + " --truth",
       "only for the built-in synthetic actor"},
      {timeline + " -o " + Path("v.mp4") + " --data " + Path("d.csv"), "the same file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const CommandResult r = RunOmokage("render " + c.args + " --quiet");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(Path("v.mp4")));
    EXPECT_FALSE(std::filesystem::exists(Path("e.csv")));
    EXPECT_FALSE(std::filesystem::exists(Path("d.txt")));
  }
}

const char kTwoLines[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 128, height: 128, fps: 10, preset: veryfast}
keyframes:
  - {time: 0, yaw: 0}
speech:
  - {time: 0.3, text: "First line.", voice: en}
  - {time: 2.5, text: "Second <line>\n & more.", voice: en}
)";

TEST_F(FrameDataCli, SubtitlesAreTheSpokenLinesInTheVideosTime) {
  const std::string timeline = Write("t.yaml", kTwoLines);
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("a.mp4") + " --subtitles " +
                       Path("a.srt") + " --quiet")
                .status,
            0);
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("b.mp4") +
                       " --frames 20: --subtitles " + Path("b.vtt") + " --quiet")
                .status,
            0);
  const std::vector<std::string> srt = Lines(Path("a.srt"));
  ASSERT_EQ(srt.size(), 8u);
  EXPECT_EQ(srt[0], "1");
  EXPECT_EQ(srt[1].substr(0, 17), "00:00:00,300 --> ");
  EXPECT_EQ(srt[2], "First line.");
  EXPECT_EQ(srt[4], "2");
  EXPECT_EQ(srt[5].substr(0, 17), "00:00:02,500 --> ");
  EXPECT_EQ(srt[6], "Second <line> & more.");
  EXPECT_LT(srt[1].substr(17), srt[5].substr(0, 12));  // the first ends before the second
  // The piece from frame 20 (2 s) holds only the second line, 0.5 s into it.
  const std::vector<std::string> vtt = Lines(Path("b.vtt"));
  ASSERT_EQ(vtt.size(), 5u);
  EXPECT_EQ(vtt[0], "WEBVTT");
  EXPECT_EQ(vtt[2].substr(0, 17), "00:00:00.500 --> ");
  EXPECT_EQ(vtt[3], "Second &lt;line&gt; &amp; more.");
  EXPECT_EQ(
      RunOmokage("render " + timeline + " -o " + Path("c.mp4") + " --subtitles " + Path("c.txt"))
          .status,
      2);
  EXPECT_FALSE(std::filesystem::exists(Path("c.mp4")));
}

}  // namespace
}  // namespace omokage
