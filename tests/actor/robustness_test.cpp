// Every prefix and many corruptions of valid files: the loaders either succeed or throw
// InputError; nothing else (no crash, no other exception, no NaN accepted).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "actor/actor_file.h"
#include "actor/mesh_file.h"
#include "actor/pts_file.h"
#include "exact_actor.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::TempDir;

// Byte prefixes: every line end, plus every 7th byte.
std::vector<size_t> PrefixLengths(const std::string& text) {
  std::vector<size_t> lengths;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i % 7 == 0 || i == text.size() || text[i] == '\n' || (i > 0 && text[i - 1] == '\n')) {
      lengths.push_back(i);
    }
  }
  return lengths;
}

// Random single-byte changes, insertions and deletions.
std::string Corrupted(const std::string& text, std::mt19937& rng) {
  static const std::string kBytes = "0123456789-.:{}[]#,\n \t'\"nae&*!|>\x01\xff";
  std::string out = text;
  std::uniform_int_distribution<int> edits(1, 3), kind(0, 2);
  for (int n = edits(rng); n > 0 && !out.empty(); --n) {
    const size_t at = std::uniform_int_distribution<size_t>(0, out.size() - 1)(rng);
    const char byte = kBytes[std::uniform_int_distribution<size_t>(0, kBytes.size() - 1)(rng)];
    switch (kind(rng)) {
      case 0:
        out[at] = byte;
        break;
      case 1:
        out.insert(out.begin() + at, byte);
        break;
      default:
        out.erase(at, 1);
    }
  }
  return out;
}

void ExpectLoadsOrInputError(const std::string& text, const std::string& manifest) {
  LoadActorOptions options;
  options.load_images = false;  // images are read by OpenCV; this test is about our parsing
  try {
    const Actor actor = ParseActor(text, manifest, options);
    for (const ActorView& view : actor.views) {
      EXPECT_TRUE(view.points.allFinite());
      EXPECT_EQ(view.points.rows(), actor.point_count);
    }
    EXPECT_GE(actor.stable.size(), 4u);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

void ExpectPtsParsesOrInputError(const std::string& text, bool allow_nan) {
  try {
    const Eigen::MatrixX2d points = ParsePts(text, "p.pts", allow_nan);
    EXPECT_GT(points.rows(), 0);
    if (!allow_nan) {
      EXPECT_TRUE(points.allFinite());
    }
  } catch (const InputError&) {
  }
}

TEST(Robustness, EveryPrefixOfAManifest) {
  TempDir dir("robust");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  const std::string text = actor.ManifestText();
  int loaded = 0;
  for (size_t length : PrefixLengths(text)) {
    ExpectLoadsOrInputError(text.substr(0, length), actor.manifest());
    if (length == text.size()) ++loaded;
  }
  EXPECT_EQ(loaded, 1);
}

TEST(Robustness, CorruptedManifests) {
  TempDir dir("robust");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  const std::string text = actor.ManifestText();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    ExpectLoadsOrInputError(Corrupted(text, rng), actor.manifest());
  }
}

TEST(Robustness, EveryPrefixAndCorruptionOfAPtsFile) {
  Eigen::MatrixX2d points(9, 2);
  for (int i = 0; i < 9; ++i) points.row(i) << 100.25 + i, 200.5 - 3 * i;
  points.row(4).setConstant(NAN);
  const std::string text = FormatPts(points);
  for (size_t length : PrefixLengths(text)) {
    ExpectPtsParsesOrInputError(text.substr(0, length), true);
    ExpectPtsParsesOrInputError(text.substr(0, length), false);
  }
  std::mt19937 rng(5);
  for (int trial = 0; trial < 500; ++trial)
    ExpectPtsParsesOrInputError(Corrupted(text, rng), trial % 2);
}

TEST(Robustness, EveryPrefixOfAPtsFileInsideAnActor) {
  TempDir dir("robust");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  const std::string pts = testing::ReadText(dir.File("smiling-0.pts"));
  for (size_t length : PrefixLengths(pts)) {
    testing::WriteText(dir.File("smiling-0.pts"), pts.substr(0, length));
    ExpectLoadsOrInputError(actor.ManifestText(), actor.manifest());
  }
}

TEST(Robustness, CorruptedMeshFiles) {
  const std::string text = "# mesh\n0 1 2\n1 2 3\n\n2 3 4\n";
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    try {
      const TriangleMesh mesh = ParseMesh(Corrupted(text, rng), "m.tri");
      EXPECT_LE(mesh.size(), 5u);
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace omokage
