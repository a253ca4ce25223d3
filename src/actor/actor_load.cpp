// LoadActor: the manifest of docs/contract.md ("Actor manifest"), checked key by key.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "actor/actor_file.h"
#include "actor/mesh_file.h"
#include "actor/pts_file.h"
#include "geometry/mesh.h"
#include "util/file_io.h"
#include "util/image_file.h"
#include "util/parallel_for.h"
#include "util/yaml_read.h"

namespace omokage {
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "omokage-actor/1";
// More feature points than any face annotation uses; beyond it the value is surely a typo.
constexpr int kMaxPoints = 100000;
// A reference coordinate, pixels: far beyond any photo, yet finite arithmetic.
constexpr double kLargestCoordinate = 1e9;

class ManifestLoader {
 public:
  ManifestLoader(const std::string& path, const LoadActorOptions& options)
      : path_(path), yaml_(path), options_(options) {
    dir_ = fs::path(path).parent_path();
  }

  Actor Load(const std::string& text) {
    const YAML::Node root = ParseYaml(text, path_);
    if (!root.IsMap()) {
      throw InputError(Loc(root), "an actor manifest is a YAML map starting with 'format: " +
                                      std::string(kFormat) + "'");
    }
    const std::map<std::string, YAML::Node> keys = yaml_.Keys(
        root, "the actor manifest",
        {"format", "name", "points", "triangles", "stable", "reference", "outline", "views"});
    CheckFormat(yaml_.Required(root, keys, "format", "format: omokage-actor/1"));
    actor_.manifest_file = path_;
    actor_.name = keys.count("name") ? Text(keys.at("name"), "name") : DefaultName();
    actor_.point_count =
        Int(yaml_.Required(root, keys, "points", "points: N (feature points per photo)"), "points",
            1, kMaxPoints);
    ReadStable(yaml_.Required(root, keys, "stable", "stable: [i, j, ...] (representative points)"));
    if (keys.count("reference")) ReadReference(keys.at("reference"));
    if (keys.count("outline")) ReadOutline(keys.at("outline"));
    ReadTriangles(yaml_.Required(root, keys, "triangles", "triangles: mesh.tri"));
    ReadViews(
        yaml_.Required(root, keys, "views", "views: [{image: ..., points: ..., expression: ...}]"));
    CheckTrianglesHaveArea();
    return std::move(actor_);
  }

 private:
  FileLoc Loc(const YAML::Node& node) const { return yaml_.Loc(node); }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    yaml_.Fail(node, what);
  }
  std::string Text(const YAML::Node& node, const std::string& what) const {
    return yaml_.String(node, what);
  }
  int Int(const YAML::Node& node, const std::string& what, int low, int high) const {
    return yaml_.Integer(node, what, low, high);
  }
  double Number(const YAML::Node& node, const std::string& what) const {
    return yaml_.Number(node, what, -kLargestCoordinate, kLargestCoordinate);
  }

  void CheckFormat(const YAML::Node& node) const {
    const std::string format = node.IsScalar() ? node.Scalar() : "";
    if (format == kFormat) return;
    if (format.rfind("omokage-timeline/", 0) == 0) {
      Fail(node, "this is a timeline (" + format +
                     "), not an actor manifest; give the actor's "
                     "manifest (format: " +
                     kFormat + ")");
    }
    Fail(node, "unknown format '" + format + "'; this omokage reads actor manifests of format " +
                   kFormat);
  }

  std::string DefaultName() const {
    const fs::path file = fs::absolute(fs::path(path_));
    if (file.stem() == "actor" && !file.parent_path().filename().empty()) {
      return file.parent_path().filename().string();
    }
    return file.stem().string();
  }

  // `written` resolved against the manifest's folder.
  std::string Resolve(const std::string& written) const {
    const fs::path path(written);
    return (path.is_absolute() ? path : dir_ / path).lexically_normal().string();
  }

  // The resolved path of an existing file named by `node`; an error naming both forms.
  std::string ExistingFile(const YAML::Node& node, const std::string& what) const {
    const std::string written = Text(node, what);
    const std::string resolved = Resolve(written);
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) {
      Fail(node, what + ": file '" + written + "' not found (looked for '" +
                     fs::absolute(resolved).string() +
                     "'); paths are relative to the manifest's folder");
    }
    return resolved;
  }

  void ReadStable(const YAML::Node& node) {
    if (!node.IsSequence())
      Fail(node, "stable must be a list of point indices, e.g. [36, 45, 30, 0, 16]");
    std::set<int> seen;
    for (size_t i = 0; i < node.size(); ++i) {
      const int index =
          Int(node[i], "stable[" + std::to_string(i) + "]", 0, actor_.point_count - 1);
      if (!seen.insert(index).second)
        Fail(node[i], "stable point " + std::to_string(index) + " is listed twice; list each once");
      actor_.stable.push_back(index);
    }
    if (actor_.stable.size() < 4) {
      Fail(node, "stable lists " + std::to_string(actor_.stable.size()) +
                     " points; the method needs at least 4 representative points, not coplanar "
                     "in 3D (eye corners, nose tip, ear roots, chin tip)");
    }
    actor_.stable_loc = Loc(node);
  }

  // outline: {head: [i, ...], body: [j, ...]}: the silhouette points.
  void ReadOutline(const YAML::Node& node) {
    const auto keys = yaml_.Keys(node, "outline", {"head", "body"});
    std::set<int> seen(actor_.stable.begin(), actor_.stable.end());
    for (const char* part : {"head", "body"}) {
      if (!keys.count(part)) continue;
      const YAML::Node list = keys.at(part);
      const std::string what = std::string("outline.") + part;
      if (!list.IsSequence()) Fail(list, what + " must be a list of point indices, e.g. [83, 84]");
      std::vector<int>& into =
          part == std::string("head") ? actor_.silhouettes.head : actor_.silhouettes.body;
      for (size_t i = 0; i < list.size(); ++i) {
        const int index =
            Int(list[i], what + "[" + std::to_string(i) + "]", 0, actor_.point_count - 1);
        if (!seen.insert(index).second) {
          Fail(list[i], "point " + std::to_string(index) +
                            " is listed twice among the stable and outline points; an outline "
                            "point is in one list only and never a stable point");
        }
        into.push_back(index);
      }
    }
  }

  void ReadReference(const YAML::Node& node) {
    if (!node.IsMap()) Fail(node, "reference must map stable point indices to [x, y, z]");
    Eigen::MatrixX3d reference(actor_.stable.size(), 3);
    std::vector<bool> given(actor_.stable.size(), false);
    for (const auto& entry : node) {
      const int index = Int(entry.first, "a reference key", 0, actor_.point_count - 1);
      const auto it = std::find(actor_.stable.begin(), actor_.stable.end(), index);
      if (it == actor_.stable.end()) {
        Fail(entry.first, "reference gives point " + std::to_string(index) +
                              ", which is not in stable; reference is for stable points only");
      }
      const size_t s = it - actor_.stable.begin();
      if (given[s]) Fail(entry.first, "reference gives point " + std::to_string(index) + " twice");
      const YAML::Node& xyz = entry.second;
      if (!xyz.IsSequence() || xyz.size() != 3) {
        Fail(xyz,
             "reference " + std::to_string(index) + " must be [x, y, z] (three numbers, pixels)");
      }
      for (int k = 0; k < 3; ++k)
        reference(s, k) = Number(xyz[k], "reference " + std::to_string(index));
      given[s] = true;
    }
    for (size_t s = 0; s < given.size(); ++s) {
      if (!given[s]) {
        Fail(node, "reference lacks stable point " + std::to_string(actor_.stable[s]) +
                       "; give every stable point, or remove reference to estimate it");
      }
    }
    actor_.reference = reference;
  }

  void ReadTriangles(const YAML::Node& node) {
    if (node.IsScalar()) {
      const std::string file = ExistingFile(node, "triangles");
      actor_.triangles = ParseMesh(ReadWholeFile(file), file, &triangle_locs_);
    } else if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) {
        const YAML::Node& t = node[i];
        const std::string what = "triangles[" + std::to_string(i) + "]";
        if (!t.IsSequence() || t.size() != 3)
          Fail(t, what + " must be three point indices [a, b, c]");
        Triangle triangle;
        for (int k = 0; k < 3; ++k) triangle[k] = Int(t[k], what, -kMaxPoints, kMaxPoints);
        actor_.triangles.push_back(triangle);
        triangle_locs_.push_back(Loc(t));
      }
    } else {
      Fail(node, "triangles must be a mesh file name or a list of [a, b, c]");
    }
    if (actor_.triangles.empty())
      Fail(node, "the mesh has no triangles; list at least one 'a b c'");
    for (size_t i = 0; i < actor_.triangles.size(); ++i) CheckTriangle(i);
  }

  void CheckTriangle(size_t i) const {
    const Triangle& t = actor_.triangles[i];
    const std::string text = "triangle " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
                             std::to_string(t[2]);
    for (int v : t) {
      if (v < 0 || v >= actor_.point_count) {
        throw InputError(triangle_locs_[i], text + ": index " + std::to_string(v) +
                                                " is out of range; points are 0 to " +
                                                std::to_string(actor_.point_count - 1));
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      throw InputError(triangle_locs_[i],
                       text + " repeats a point; a triangle needs three different points");
    }
  }

  void ReadViews(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0) {
      Fail(node, "views must be a list of {image, points, expression}, two or more per expression");
    }
    actor_.views_loc = Loc(node);
    std::vector<YAML::Node> first_of_expression;
    std::vector<int> counts;
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node& item = node[i];
      const std::string where = "views[" + std::to_string(i) + "].";
      if (!item.IsMap())
        Fail(item, "views[" + std::to_string(i) + "] must be a map {image, points, expression}");
      const auto keys = yaml_.Keys(item, "views[" + std::to_string(i) + "]",
                                   {"image", "points", "expression", "matte"});
      ActorView view;
      const YAML::Node expression = yaml_.Required(item, keys, "expression", "expression: neutral");
      const std::string name = Text(expression, where + "expression");
      view.expression = actor_.ExpressionIndex(name);
      if (view.expression < 0) {
        view.expression = static_cast<int>(actor_.expressions.size());
        actor_.expressions.push_back(name);
        first_of_expression.push_back(expression);
        counts.push_back(0);
      }
      ++counts[view.expression];
      ReadViewPoints(yaml_.Required(item, keys, "points", "points: FILE.pts"), where, view);
      ReadViewImage(yaml_.Required(item, keys, "image", "image: FILE.png"), where, view);
      if (keys.count("matte")) ReadViewMatte(keys.at("matte"), where, view);
      actor_.views.push_back(std::move(view));
    }
    DecodeImages();
    for (size_t e = 0; e < counts.size(); ++e) {
      if (counts[e] < 2) {
        Fail(first_of_expression[e], "expression '" + actor_.expressions[e] + "' has only " +
                                         std::to_string(counts[e]) +
                                         " view; every expression needs at least two photos "
                                         "from different directions");
      }
    }
  }

  void ReadViewPoints(const YAML::Node& node, const std::string& where, ActorView& view) const {
    const std::string file = ExistingFile(node, where + "points");
    view.points_file = node.Scalar();
    view.points = LoadPts(file, /*allow_nan=*/false);
    if (view.points.rows() != actor_.point_count) {
      Fail(node, "'" + view.points_file + "' has " + std::to_string(view.points.rows()) +
                     " points but the manifest says points: " + std::to_string(actor_.point_count) +
                     "; every photo needs the same points, in the same order");
    }
  }

  void ReadViewImage(const YAML::Node& node, const std::string& where, ActorView& view) {
    const std::string file = ExistingFile(node, where + "image");
    view.image_file = node.Scalar();
    if (options_.load_images) images_.push_back({node, file});
  }

  void ReadViewMatte(const YAML::Node& node, const std::string& where, ActorView& view) {
    const std::string file = ExistingFile(node, where + "matte");
    view.matte_file = node.Scalar();
    if (options_.load_images) {
      mattes_.push_back({node, file});
      matte_views_.push_back(actor_.views.size());
    }
  }

  // The photos, decoded in parallel (PNG decoding dominated an actor's loading time);
  // the first unreadable one in manifest order is the error.
  void DecodeImages() {
    ParallelFor(images_.size(),
                [&](size_t i) { actor_.views[i].image = ReadImageFile(images_[i].file); });
    for (size_t i = 0; i < images_.size(); ++i) {
      if (actor_.views[i].image.empty()) {
        Fail(images_[i].node, "cannot read the image '" + actor_.views[i].image_file + "' (" +
                                  images_[i].file + "); give a PNG or JPEG photo");
      }
    }
    DecodeMattes();
  }

  // The mattes, grey (a colour one is made grey), each the size of its photo.
  void DecodeMattes() {
    std::vector<cv::Mat> decoded(mattes_.size());
    ParallelFor(mattes_.size(), [&](size_t i) { decoded[i] = ReadImageFile(mattes_[i].file); });
    for (size_t i = 0; i < mattes_.size(); ++i) {
      ActorView& view = actor_.views[matte_views_[i]];
      if (decoded[i].empty()) {
        Fail(mattes_[i].node, "cannot read the matte '" + view.matte_file + "' (" +
                                  mattes_[i].file + "); give a PNG (white on the person)");
      }
      if (decoded[i].size() != view.image.size()) {
        Fail(mattes_[i].node, "the matte '" + view.matte_file + "' is " +
                                  std::to_string(decoded[i].cols) + "x" +
                                  std::to_string(decoded[i].rows) + " but its photo is " +
                                  std::to_string(view.image.cols) + "x" +
                                  std::to_string(view.image.rows) + "; give one the photo's size");
      }
      cv::transform(decoded[i], view.matte, cv::Matx13f(0.114f, 0.587f, 0.299f));  // grey
    }
  }

  // A triangle flat in every photo cannot be warped from any of them.
  void CheckTrianglesHaveArea() const {
    for (size_t i = 0; i < actor_.triangles.size(); ++i) {
      const Triangle& t = actor_.triangles[i];
      bool has_area = false;
      for (const ActorView& view : actor_.views) {
        const Eigen::RowVector2d ab = view.points.row(t[1]) - view.points.row(t[0]);
        const Eigen::RowVector2d ac = view.points.row(t[2]) - view.points.row(t[0]);
        const double area = 0.5 * std::abs(SignedTriangleArea2(view.points, t));
        const double scale = std::max({ab.squaredNorm(), ac.squaredNorm(), 1e-300});
        if (area > 1e-9 * scale && area > 1e-12) has_area = true;
      }
      if (!has_area) {
        throw InputError(triangle_locs_[i],
                         "triangle " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
                             std::to_string(t[2]) +
                             " has zero area in every photo; remove it or fix its points");
      }
    }
  }

  std::string path_;
  YamlReader yaml_;
  fs::path dir_;
  LoadActorOptions options_;
  Actor actor_;
  std::vector<FileLoc> triangle_locs_;
  struct PendingImage {
    YAML::Node node;   // where the manifest names it, for the error
    std::string file;  // its path
  };
  std::vector<PendingImage> images_;  // one per view, in order, when images are loaded
  std::vector<PendingImage> mattes_;  // the views' that have one, in order
  std::vector<size_t> matte_views_;   // which view each of mattes_ is
};

}  // namespace

Actor ParseActor(const std::string& text, const std::string& manifest_path,
                 const LoadActorOptions& options) {
  try {
    return ManifestLoader(manifest_path, options).Load(text);
  } catch (const YAML::Exception& e) {
    // Any other surprise from yaml-cpp is still a problem of the input.
    throw InputError(FileLoc{manifest_path, e.mark.line + 1, e.mark.column + 1},
                     "cannot read the manifest: " + e.msg);
  }
}

std::string ActorManifestPath(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  const fs::path manifest = fs::path(path) / kActorManifestName;
  if (!fs::exists(manifest, ec)) {
    throw InputError(FileLoc{path}, std::string("is a folder without ") + kActorManifestName +
                                        "; give an actor folder (as 'omokage actor build' "
                                        "writes) or the actor's manifest");
  }
  return manifest.string();
}

Actor LoadActor(const std::string& manifest_path, const LoadActorOptions& options) {
  return ParseActor(ReadWholeFile(manifest_path), manifest_path, options);
}

}  // namespace omokage
