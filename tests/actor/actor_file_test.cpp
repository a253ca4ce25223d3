#include "actor/actor_file.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "exact_actor.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::TempDir;
using testing::WriteText;

// The manifest written by ExactActor (default spec), line by line:
//   1 format, 2 name, 3 points, 4 triangles, 5 stable, 6 reference:, 7..11 its entries,
//   12 views:, then per view k (neutral-0, neutral-1, smiling-0, smiling-1):
//   13+3k image, 14+3k points, 15+3k expression.
class ActorFileTest : public ::testing::Test {
 protected:
  ActorFileTest() : dir_("actor-file"), actor_(ExactActorSpec{}, dir_.path()) {}

  std::string Replaced(const std::string& from, const std::string& to) const {
    std::string text = actor_.ManifestText();
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

  // The error of loading `text` as the manifest; checks it is one line at `line`.
  InputError ErrorOf(const std::string& text, int line, const std::string& says) const {
    try {
      ParseActor(text, actor_.manifest());
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.loc().line, line) << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return e;
    }
    ADD_FAILURE() << "no error; wanted '" << says << "' for:\n" << text;
    return InputError("none");
  }

  void ExpectError(const std::string& from, const std::string& to, int line,
                   const std::string& says) const {
    const InputError e = ErrorOf(Replaced(from, to), line, says);
    EXPECT_EQ(e.loc().file, actor_.manifest()) << e.what();
  }

  TempDir dir_;
  ExactActor actor_;
};

TEST_F(ActorFileTest, LoadsTheManifestAndEveryFile) {
  const Actor actor = LoadActor(actor_.manifest());
  EXPECT_EQ(actor.name, "exact");
  EXPECT_EQ(actor.manifest_file, actor_.manifest());
  EXPECT_EQ(actor.point_count, 12);
  EXPECT_EQ(actor.triangles.size(), 10u);
  EXPECT_EQ(actor.stable, (std::vector<int>{0, 1, 2, 3, 4}));
  ASSERT_TRUE(actor.reference.has_value());
  EXPECT_EQ(actor.reference->rows(), 5);
  EXPECT_EQ(actor.expressions, (std::vector<std::string>{"neutral", "smiling"}));
  ASSERT_EQ(actor.views.size(), 4u);
  EXPECT_EQ(actor.views[2].expression, 1);
  EXPECT_EQ(actor.views[2].image_file, "smiling-0.png");
  EXPECT_EQ(actor.views[2].points_file, "smiling-0.pts");
  EXPECT_EQ(actor.views[2].points, LoadPts(dir_.File("smiling-0.pts")));
  EXPECT_EQ(actor.views[3].image.size(), cv::Size(8, 8));
  EXPECT_EQ(actor.views[3].image.type(), CV_8UC3);
  EXPECT_EQ(actor.ExpressionIndex("smiling"), 1);
  EXPECT_EQ(actor.ExpressionIndex("angry"), -1);
  EXPECT_EQ(actor.stable_loc.line, 5);
  EXPECT_EQ(actor.views_loc.line, 13);
}

TEST_F(ActorFileTest, PointsOnlyLoadSkipsImages) {
  LoadActorOptions options;
  options.load_images = false;
  const Actor actor = LoadActor(actor_.manifest(), options);
  ASSERT_EQ(actor.views.size(), 4u);
  EXPECT_TRUE(actor.views[0].image.empty());
  EXPECT_EQ(actor.views[0].points.rows(), 12);
}

TEST_F(ActorFileTest, GeometryInputCarriesTheViews) {
  const Actor actor = LoadActor(actor_.manifest());
  const GeometryInput input = GeometryInputOf(actor);
  EXPECT_EQ(input.expressions, actor.expressions);
  EXPECT_EQ(input.view_expression, (std::vector<int>{0, 0, 1, 1}));
  ASSERT_EQ(input.views.size(), 4u);
  EXPECT_EQ(input.views[1], actor.views[1].points);
  EXPECT_EQ(input.stable, actor.stable);
  EXPECT_EQ(*input.reference, *actor.reference);
}

TEST_F(ActorFileTest, MissingManifestNamesIt) {
  try {
    LoadActor(dir_.File("nothing.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, dir_.File("nothing.yaml"));
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

TEST_F(ActorFileTest, FormatErrors) {
  ExpectError("omokage-actor/1", "omokage-actor/2", 1, "unknown format 'omokage-actor/2'");
  ExpectError("omokage-actor/1", "omokage-timeline/1", 1, "this is a timeline");
  ExpectError("format: omokage-actor/1\n", "", 1, "missing key 'format'");
  ErrorOf("", 0, "YAML map");
  ErrorOf("- a\n- b\n", 1, "YAML map");
}

TEST_F(ActorFileTest, MalformedYamlNamesTheLine) {
  ExpectError("stable: [0, 1, 2, 3, 4]", "stable: [0, 1, 2, 3, 4", 6, "not valid YAML");
  ExpectError("    points: neutral-0.pts", "\tpoints: neutral-0.pts", 14, "not valid YAML");
}

TEST_F(ActorFileTest, KeyErrors) {
  ExpectError("points: 12", "pionts: 12", 3,
              "unknown key 'pionts' in the actor manifest; did you mean 'points'?");
  ExpectError("name: exact\n", "name: exact\nname: again\n", 3, "given twice");
  ExpectError("triangles: mesh.tri\n", "", 1, "missing key 'triangles'");
  ExpectError("stable: [0, 1, 2, 3, 4]\n", "", 1, "missing key 'stable'");
  ExpectError("    expression: neutral\n  - image: neutral-1.png",
              "    expresion: neutral\n  - image: neutral-1.png", 15,
              "unknown key 'expresion' in views[0]; did you mean 'expression'?");
  ExpectError("  - image: neutral-0.png\n", "  - imag: neutral-0.png\n", 13,
              "did you mean 'image'");
}

TEST_F(ActorFileTest, PointCountErrors) {
  ExpectError("points: 12", "points: 0", 3, "points must be a whole number from 1");
  ExpectError("points: 12", "points: twelve", 3, "points must be a whole number");
  ExpectError("points: 12", "points: 12.5", 3, "points must be a whole number");
  ExpectError("points: 12", "points: 99999999999", 3, "points must be a whole number");
  ExpectError("points: 12", "points: [12]", 3, "points must be a whole number");
  ExpectError("points: 12", "points: 13", 14,
              "'neutral-0.pts' has 12 points but the manifest says points: 13");
}

TEST_F(ActorFileTest, TriangleErrors) {
  ExpectError("triangles: mesh.tri", "triangles: [[0, 1, 99]]", 4, "index 99 is out of range");
  ExpectError("triangles: mesh.tri", "triangles: [[0, 1, -1]]", 4, "index -1 is out of range");
  ExpectError("triangles: mesh.tri", "triangles: [[0, 1, 1]]", 4, "repeats a point");
  ExpectError("triangles: mesh.tri", "triangles: [[0, 1]]", 4, "three point indices");
  ExpectError("triangles: mesh.tri", "triangles: []", 4, "no triangles");
  ExpectError("triangles: mesh.tri", "triangles: nowhere.tri", 4, "file 'nowhere.tri' not found");
}

TEST_F(ActorFileTest, MeshFileErrorsNameTheMeshLine) {
  WriteText(dir_.File("mesh.tri"), "# a comment\n0 1 2\n\n3 4 40\n");
  const InputError e = ErrorOf(actor_.ManifestText(), 4, "index 40 is out of range");
  EXPECT_EQ(e.loc().file, dir_.File("mesh.tri"));
  WriteText(dir_.File("mesh.tri"), "0 1 2\n3 x 5\n");
  EXPECT_EQ(ErrorOf(actor_.ManifestText(), 2, "'x' is not a point index").loc().column, 3);
  WriteText(dir_.File("mesh.tri"), "0 1 2\n3 4\n");
  ErrorOf(actor_.ManifestText(), 2, "three point indices");
}

TEST_F(ActorFileTest, TriangleFlatInEveryPhotoIsAnError) {
  // Point 7 halfway between 5 and 6 in every photo: triangle 5 6 7 has no area anywhere.
  for (const char* name : {"neutral-0.pts", "neutral-1.pts", "smiling-0.pts", "smiling-1.pts"}) {
    Eigen::MatrixX2d points = LoadPts(dir_.File(name));
    points.row(7) = 0.5 * (points.row(5) + points.row(6));
    SavePts(dir_.File(name), points);
  }
  ExpectError("triangles: mesh.tri", "triangles: [[0, 1, 2], [5, 6, 7]]", 4,
              "zero area in every photo");
  WriteText(dir_.File("mesh.tri"), "0 1 2\n5 6 7\n");
  EXPECT_EQ(ErrorOf(actor_.ManifestText(), 2, "triangle 5 6 7").loc().file, dir_.File("mesh.tri"));
}

TEST_F(ActorFileTest, StableErrors) {
  const std::string stable = "stable: [0, 1, 2, 3, 4]";
  ExpectError(stable, "stable: [0, 1, 2, 3, 40]", 5,
              "stable[4] must be a whole number from 0 to 11");
  ExpectError(stable, "stable: [0, 1, 2, 3, 3]", 5, "stable point 3 is listed twice");
  ExpectError(stable, "stable: [0, 1, 2]", 5, "at least 4 representative points");
  ExpectError(stable, "stable: 3", 5, "stable must be a list");
  ExpectError(stable, "stable: [0, 1, a, 3, 4]", 5, "stable[2] must be a whole number");
}

TEST_F(ActorFileTest, ReferenceErrors) {
  ExpectError("  4: [", "  7: [", 11, "point 7, which is not in stable");
  ExpectError("  4: [", "  3: [", 11, "the key '3' is given twice");
  ExpectError("  4: [", "  x: [", 11, "a reference key must be a whole number");
  const std::string manifest = actor_.ManifestText();
  ErrorOf(manifest.substr(0, manifest.find("reference:")) + "reference: [1, 2]\n" +
              manifest.substr(manifest.find("views:")),
          6, "reference must map");
  std::string text = Replaced("  4: [", "  4: [1, 2]\n  9999: [");
  ErrorOf(text, 11, "reference 4 must be [x, y, z]");
  text = Replaced("  4: [", "  4: [.nan, 2, 3]\n  9999: [");
  ErrorOf(text, 11, "reference 4 is NaN");
  text = Replaced("  4: [", "  4: [abc, 2, 3]\n  9999: [");
  ErrorOf(text, 11, "reference 4 must be a number, got 'abc'");
  const size_t at = actor_.ManifestText().find("  4: [");
  const size_t end = actor_.ManifestText().find('\n', at);
  ExpectError(actor_.ManifestText().substr(at, end - at + 1), "", 7, "lacks stable point 4");
}

TEST_F(ActorFileTest, ViewFileErrorsNameWrittenAndResolvedPaths) {
  const InputError e = ErrorOf(Replaced("image: neutral-0.png", "image: photos/nope.png"), 13,
                               "file 'photos/nope.png' not found");
  EXPECT_NE(std::string(e.what()).find((dir_.path() / "photos/nope.png").string()),
            std::string::npos)
      << e.what();
  ExpectError("points: neutral-1.pts", "points: nope.pts", 17,
              "views[1].points: file 'nope.pts' not found");
  WriteText(dir_.File("neutral-1.png"), "not an image");
  ExpectError("name: exact", "name: exact", 16, "cannot read the image 'neutral-1.png'");
}

TEST_F(ActorFileTest, BadCoordinatesInAViewNameThePtsLine) {
  WriteText(dir_.File("smiling-1.pts"), "version: 1\nn_points: 12\n{\n" + std::string("1 2\n") +
                                            "nan nan\n" + std::string(10, '\0') + "}\n");
  InputError e = ErrorOf(actor_.ManifestText(), 5, "nan coordinate");
  EXPECT_EQ(e.loc().file, dir_.File("smiling-1.pts"));
  WriteText(dir_.File("smiling-1.pts"), "version: 1\nn_points: 12\n{\n1 2\n3 four\n");
  e = ErrorOf(actor_.ManifestText(), 5, "'four' is not a number");
  EXPECT_EQ(e.loc().file, dir_.File("smiling-1.pts"));
}

TEST_F(ActorFileTest, ExpressionNeedsTwoViews) {
  ExpectError("    expression: smiling\n", "    expression: angry\n", 21,
              "expression 'angry' has only 1 view");
}

TEST_F(ActorFileTest, ViewListErrors) {
  const std::string text = actor_.ManifestText();
  const std::string head = text.substr(0, text.find("views:"));
  ErrorOf(head + "views: []\n", 12, "views must be a list");
  ErrorOf(head + "views:\n  - neutral-0.png\n", 13, "views[0] must be a map");
  ErrorOf(head + "views:\n  - {image: neutral-0.png, expression: neutral}\n", 13,
          "missing key 'points'");
  ErrorOf(head + "views:\n  - {image: neutral-0.png, points: neutral-0.pts, expression: [a]}\n", 13,
          "views[0].expression must be a text value");
}

TEST_F(ActorFileTest, NameDefaultsToTheFolder) {
  const std::string text = Replaced("name: exact\n", "");
  EXPECT_EQ(ParseActor(text, actor_.manifest()).name, dir_.path().filename().string());
}

TEST_F(ActorFileTest, InlineTrianglesAndRelativeFolders) {
  std::filesystem::create_directories(dir_.path() / "sub");
  std::filesystem::rename(dir_.File("neutral-0.pts"), dir_.File("sub/n0.pts"));
  const Actor actor =
      ParseActor(Replaced("points: neutral-0.pts", "points: sub/../sub/n0.pts").replace(0, 0, ""),
                 actor_.manifest());
  EXPECT_EQ(actor.views[0].points_file, "sub/../sub/n0.pts");
  std::filesystem::rename(dir_.File("sub/n0.pts"), dir_.File("neutral-0.pts"));
  const Actor inline_mesh = ParseActor(
      Replaced("triangles: mesh.tri", "triangles: [[0, 1, 2], [2, 3, 4]]").replace(0, 0, ""),
      actor_.manifest());
  EXPECT_EQ(inline_mesh.triangles, (TriangleMesh{{0, 1, 2}, {2, 3, 4}}));
}

TEST_F(ActorFileTest, OutlineListsTheSilhouettePoints) {
  const Actor actor = ParseActor(Replaced("views:", "outline: {head: [5, 6], body: [7]}\nviews:"),
                                 actor_.manifest());
  EXPECT_EQ(actor.silhouettes.head, (std::vector<int>{5, 6}));
  EXPECT_EQ(actor.silhouettes.body, (std::vector<int>{7}));
  EXPECT_TRUE(LoadActor(actor_.manifest()).silhouettes.empty());
}

TEST_F(ActorFileTest, OutlineErrors) {
  const auto outline = [&](const std::string& value, const std::string& says) {
    ErrorOf(Replaced("views:", "outline: " + value + "\nviews:"), 12, says);
  };
  outline("{head: [40]}", "outline.head[0] must be a whole number from 0 to 11");
  outline("{body: [3]}", "point 3 is listed twice among the stable and outline points");
  outline("{head: [6], body: [6]}", "point 6 is listed twice");
  outline("{head: 6}", "outline.head must be a list of point indices");
  outline("{hed: [6]}", "did you mean 'head'");
  outline("[6, 7]", "outline");
}

TEST_F(ActorFileTest, MattesAreReadGreyAndMustMatchTheirPhoto) {
  cv::Mat matte(8, 8, CV_8U, cv::Scalar(0));
  matte(cv::Rect(0, 0, 4, 8)).setTo(255);
  WriteImageAtomically(dir_.File("neutral-0.matte.png"), matte);
  const std::string with_matte =
      Replaced("expression: neutral\n", "expression: neutral\n    matte: neutral-0.matte.png\n");
  const Actor actor = ParseActor(with_matte, actor_.manifest());
  EXPECT_EQ(actor.views[0].matte_file, "neutral-0.matte.png");
  ASSERT_EQ(actor.views[0].matte.type(), CV_8U);
  EXPECT_EQ(cv::norm(actor.views[0].matte, matte, cv::NORM_INF), 0);
  EXPECT_TRUE(actor.views[1].matte.empty());

  ErrorOf(Replaced("expression: neutral\n", "expression: neutral\n    matte: nope.png\n"), 16,
          "views[0].matte: file 'nope.png' not found");
  WriteImageAtomically(dir_.File("small.png"), cv::Mat(4, 4, CV_8U, cv::Scalar(255)));
  ErrorOf(Replaced("expression: neutral\n", "expression: neutral\n    matte: small.png\n"), 16,
          "the matte 'small.png' is 4x4 but its photo is 8x8");
  WriteText(dir_.File("broken.png"), "not an image");
  ErrorOf(Replaced("expression: neutral\n", "expression: neutral\n    matte: broken.png\n"), 16,
          "cannot read the matte 'broken.png'");
}

TEST(ActorSave, MattesAreSavedBesideTheirPhotos) {
  TempDir dir("actor-save");
  const ExactActor exact(ExactActorSpec{}, dir.path() / "in");
  Actor actor = LoadActor(exact.manifest());
  actor.views[2].matte = cv::Mat(8, 8, CV_8U, cv::Scalar(0));
  actor.views[2].matte(cv::Rect(2, 2, 3, 3)).setTo(255);
  SaveActor(actor, (dir.path() / "out").string());
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "smiling-0.matte.png"));
  const Actor back = LoadActor((dir.path() / "out" / "actor.yaml").string());
  ASSERT_FALSE(back.views[2].matte.empty());
  EXPECT_EQ(cv::norm(back.views[2].matte, actor.views[2].matte, cv::NORM_INF), 0);
  EXPECT_TRUE(back.views[0].matte.empty());
}

TEST(ActorSave, SaveThenLoadGivesTheSameActor) {
  TempDir dir("actor-save");
  const ExactActor exact(ExactActorSpec{}, dir.path() / "in");
  Actor actor = LoadActor(exact.manifest());
  actor.name = "a name: with \"quotes\"";
  actor.views[1].image_file = "";  // generated names for this one
  actor.views[1].points_file = "";
  actor.views[3].image_file = "../escape.png";  // never written outside the folder
  actor.silhouettes = {{5, 6}, {7, 8, 9}};
  SaveActor(actor, (dir.path() / "out").string());
  const Actor back = LoadActor((dir.path() / "out" / "actor.yaml").string());
  EXPECT_EQ(back.silhouettes.head, actor.silhouettes.head);
  EXPECT_EQ(back.silhouettes.body, actor.silhouettes.body);
  EXPECT_EQ(back.name, actor.name);
  EXPECT_EQ(back.point_count, actor.point_count);
  EXPECT_EQ(back.triangles, actor.triangles);
  EXPECT_EQ(back.stable, actor.stable);
  EXPECT_EQ(*back.reference, *actor.reference);
  EXPECT_EQ(back.expressions, actor.expressions);
  ASSERT_EQ(back.views.size(), actor.views.size());
  for (size_t i = 0; i < actor.views.size(); ++i) {
    EXPECT_EQ(back.views[i].points, actor.views[i].points) << i;
    EXPECT_EQ(back.views[i].expression, actor.views[i].expression);
    EXPECT_EQ(cv::norm(back.views[i].image, actor.views[i].image, cv::NORM_INF), 0) << i;
  }
  EXPECT_EQ(back.views[0].image_file, "neutral-0.png");
  EXPECT_EQ(back.views[1].image_file, "neutral-1.png");
  EXPECT_EQ(back.views[3].image_file, "smiling-1.png");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "escape.png"));
}

TEST(ActorSave, WithoutReferenceAndWithOddExpressionNames) {
  TempDir dir("actor-save");
  const ExactActor exact(ExactActorSpec{12, {"neutral", "wide/open"}, 2, 3, false},
                         dir.path() / "in");
  Actor actor = LoadActor(exact.manifest());
  for (ActorView& view : actor.views) view.image_file = view.points_file = "";
  SaveActor(actor, (dir.path() / "out").string());
  const Actor back = LoadActor((dir.path() / "out" / "actor.yaml").string());
  EXPECT_FALSE(back.reference.has_value());
  EXPECT_EQ(back.expressions[1], "wide/open");
  EXPECT_EQ(back.views[2].points_file, "wide_open-0.pts");
  EXPECT_EQ(back.views[2].points, actor.views[2].points);
}

TEST(ActorSave, ViewWithoutImageIsAFailure) {
  TempDir dir("actor-save");
  const ExactActor exact(ExactActorSpec{}, dir.path() / "in");
  LoadActorOptions options;
  options.load_images = false;
  const Actor actor = LoadActor(exact.manifest(), options);
  EXPECT_THROW(SaveActor(actor, (dir.path() / "out").string()), Failure);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "actor.yaml"));
}

}  // namespace
}  // namespace omokage

namespace omokage {
namespace {

TEST(BuildFaceGeometry, EngineErrorsAreLocatedAtTheManifest) {
  testing::TempDir dir("actor-geometry");
  testing::ExactActorSpec spec;
  spec.flat_stable = true;
  const testing::ExactActor actor(spec, dir.path());
  const Actor loaded = LoadActor(actor.manifest());
  try {
    BuildFaceGeometry(loaded);
    FAIL() << "coplanar stable points accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, actor.manifest()) << e.what();
    EXPECT_GT(e.loc().line, 0) << e.what();
  }
}

TEST(BuildFaceGeometry, AGoodActorBuilds) {
  testing::TempDir dir("actor-geometry");
  const testing::ExactActor actor(testing::ExactActorSpec{}, dir.path());
  const FaceGeometry geometry = BuildFaceGeometry(LoadActor(actor.manifest()));
  EXPECT_EQ(geometry.point_count(), 12);
  EXPECT_EQ(geometry.expression_count(), 2);
  EXPECT_FALSE(geometry.reference_is_estimated());
}

}  // namespace
}  // namespace omokage
