#include "landmarks/actor_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <set>

#include "actor/mesh_file.h"
#include "actor/pts_file.h"
#include "landmarks/head_outline.h"
#include "landmarks/person_outline.h"
#include "landmarks/person_reference.h"
#include "landmarks/plausibility.h"
#include "landmarks/shape_mesh.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"
#include "util/input_file.h"

namespace omokage {
namespace fs = std::filesystem;

namespace {

struct FoundPhoto {
  cv::Mat image;
  PhotoShape shape;         ///< the face's points: the extended scheme, or the .pts's scheme
  Eigen::MatrixX2d points;  ///< every point: the face's, then (iBUG) the person's outline
  cv::Mat matte;            ///< the person's matte the outline was traced on, or empty
};

// 68 points (dlib's scheme), 83 (with the forehead arc, as 'omokage actor points' writes
// them) or 107 (with the person's outline too, as actor folders hold them).
bool IsIbugCount(Eigen::Index rows) {
  return rows == kIbugPointCount || rows == kExtendedPointCount || rows == kPersonPointCount;
}

FoundPhoto FindPoints(const PhotoInput& photo, const BuildOptions& options,
                      std::unique_ptr<LandmarkDetector>* detector, BuildLog* log) {
  FoundPhoto found;
  found.shape.name = photo.path;
  CheckInputFile(photo.path, "check the photo's path");
  found.image = ReadImageFile(photo.path);
  if (found.image.empty()) {
    throw InputError(FileLoc{photo.path}, "cannot read the photo; give a PNG or JPEG file");
  }
  std::error_code ec;
  const std::string pts = fs::path(photo.path).replace_extension(".pts").string();
  std::string how;
  if (fs::is_regular_file(pts, ec)) {
    found.points = LoadPts(pts);
    found.shape.ibug = IsIbugCount(found.points.rows());
    how = std::to_string(found.points.rows()) + " points read from " + pts;
  } else {
    if (!*detector) *detector = std::make_unique<LandmarkDetector>(options.model_path);
    const FaceDetection face = (*detector)->Detect(found.image, photo.path);
    found.points = face.points;
    found.shape.box = face.box;
    found.shape.ibug = true;
    how = "face found, 68 points placed";
    if (face.faces_found > 1) {
      log->warnings.push_back(photo.path + ": " + std::to_string(face.faces_found) +
                              " faces found; the largest is used");
    }
  }
  if (found.points.rows() == kIbugPointCount) found.points = ExtendIbugPoints(found.points);
  if (found.shape.ibug && found.points.rows() == kExtendedPointCount) {
    found.points = AddPersonOutline(found.image, found.points, &found.matte);
    how += ", the person's outline traced";
  }
  found.shape.points =
      found.shape.ibug ? Eigen::MatrixX2d(found.points.topRows(kExtendedPointCount)) : found.points;
  log->lines.push_back(photo.path + ": " + how);
  found.shape.image = found.image;
  return found;
}

// Six points spread over a shape of unknown scheme: the extremes left, right, top and
// bottom, the point nearest the centre (on a face, the nose: out of the others' plane)
// and the one farthest from all of those.
std::vector<int> SpreadOutPoints(const Eigen::MatrixX2d& shape) {
  std::vector<int> chosen;
  auto add = [&](Eigen::Index i) {
    if (std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(int(i));
  };
  Eigen::Index i;
  shape.col(0).minCoeff(&i), add(i);
  shape.col(0).maxCoeff(&i), add(i);
  shape.col(1).minCoeff(&i), add(i);
  shape.col(1).maxCoeff(&i), add(i);
  (shape.rowwise() - shape.colwise().mean()).rowwise().squaredNorm().minCoeff(&i), add(i);
  while (chosen.size() < 6 && chosen.size() < static_cast<size_t>(shape.rows())) {
    Eigen::VectorXd nearest = Eigen::VectorXd::Constant(shape.rows(), 1e300);
    for (int c : chosen) {
      nearest = nearest.cwiseMin((shape.rowwise() - shape.row(c)).rowwise().squaredNorm());
    }
    nearest.maxCoeff(&i), add(i);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

void CheckPointCounts(const std::vector<FoundPhoto>& found) {
  for (const FoundPhoto& f : found) {
    if (f.points.rows() != found.front().points.rows()) {
      throw InputError(FileLoc{f.shape.name},
                       "has " + std::to_string(f.points.rows()) + " points but " +
                           found.front().shape.name + " has " +
                           std::to_string(found.front().points.rows()) +
                           "; give every photo a .pts in the same scheme, or none");
    }
  }
}

// Triangles that no photo shows with any area: the inner lips of mouths closed in
// every photo, whose points coincide. Their points coincide in every synthesized view
// too, so they never need drawing; kept, they would make the actor unloadable.
void DropFlatEverywhere(const std::vector<FoundPhoto>& found, TriangleMesh* mesh) {
  std::erase_if(*mesh, [&](const Triangle& t) {
    for (const FoundPhoto& f : found) {
      const Eigen::MatrixX2d& p = f.points;
      const double edge2 = std::max({(p.row(t[1]) - p.row(t[0])).squaredNorm(),
                                     (p.row(t[2]) - p.row(t[0])).squaredNorm(), 1e-300});
      const double area2 = std::abs(SignedTriangleArea2(p, t));
      if (area2 > 2e-9 * edge2 && area2 > 2e-12) return false;  // as the actor loader asks
    }
    return true;
  });
}

// The face: Delaunay on the mean face; then, with the person's outline, a strip from the
// face's border out to the outline (Delaunay would fill the outline's hull, bridging the
// background between the hair and the shoulders).
TriangleMesh PersonMesh(const std::vector<FoundPhoto>& found, BuildLog* log) {
  std::vector<Eigen::MatrixX2d> faces, people;
  for (const FoundPhoto& f : found) faces.push_back(f.shape.points), people.push_back(f.points);
  TriangleMesh mesh = DelaunayMesh(MeanShape(faces));
  DropFlatEverywhere(found, &mesh);
  if (!found.front().shape.ibug || found.front().points.rows() != kPersonPointCount) return mesh;
  std::vector<int> ring(kOutlinePointCount);
  std::iota(ring.begin(), ring.end(), kExtendedPointCount);
  const TriangleMesh strip = RingStrip(mesh, ring, people);
  if (strip.empty()) {
    log->warnings.push_back(
        "the face's mesh has no single border, so the person's outline is not joined to it: "
        "frames show the face only; check the points on 'omokage actor sheet'");
  }
  mesh.insert(mesh.end(), strip.begin(), strip.end());
  DropFlatEverywhere(found, &mesh);
  std::sort(mesh.begin(), mesh.end());
  return mesh;
}

TriangleMesh ChooseMesh(const std::vector<FoundPhoto>& found, const BuildOptions& options,
                        BuildLog* log) {
  const int points = static_cast<int>(found.front().points.rows());
  if (!options.mesh_file) return PersonMesh(found, log);
  std::vector<FileLoc> locs;
  TriangleMesh mesh = ParseMesh(ReadWholeFile(*options.mesh_file), *options.mesh_file, &locs);
  for (size_t t = 0; t < mesh.size(); ++t) {
    for (int v : mesh[t]) {
      if (v < 0 || v >= points) {
        throw InputError(locs[t], "point index " + std::to_string(v) + " is not in 0.." +
                                      std::to_string(points - 1) + "; fix the mesh file");
      }
    }
  }
  if (mesh.empty()) throw InputError(FileLoc{*options.mesh_file}, "the mesh has no triangles");
  return mesh;
}

// The person's own shape and the photos' directions, for photos in the iBUG scheme
// whose stable points are all rigid ones (person_reference.h).
std::optional<PersonReference> FitPerson(const std::vector<FoundPhoto>& found, const Actor& actor) {
  if (!found.front().shape.ibug || !AllRigid(actor.stable)) return std::nullopt;
  std::vector<Eigen::MatrixX2d> points;
  for (const FoundPhoto& f : found) points.push_back(f.points);
  return FitPersonReference(points, actor.stable);
}

std::vector<int> ChosenStable(const std::vector<FoundPhoto>& found, const BuildOptions& options) {
  const bool ibug = found.front().shape.ibug;
  const std::vector<int> stable = options.stable ? *options.stable
                                  : ibug         ? DefaultStablePoints()
                                                 : SpreadOutPoints(found.front().points);
  const Eigen::Index points = found.front().points.rows();
  for (int s : stable) {
    if (s < 0 || s >= points) {
      throw InputError("--stable: point " + std::to_string(s) + " is not in 0.." +
                       std::to_string(points - 1));
    }
  }
  for (int s : stable) {
    if (ibug && points == kPersonPointCount && s >= kExtendedPointCount) {
      throw InputError("--stable: point " + std::to_string(s) +
                       " is on the person's outline, a silhouette that slides over the person "
                       "as the head turns, not a fixed spot; choose among 0.." +
                       std::to_string(kExtendedPointCount - 1));
    }
  }
  if (stable.size() < 4) throw InputError("--stable needs at least 4 points");
  return stable;
}

// The reference, when the person's shape was fitted, and each photo's direction in the
// log; otherwise a warning that the front is only the first photo's direction.
void ChooseReference(const std::vector<FoundPhoto>& found,
                     const std::optional<PersonReference>& fit, Actor* actor, BuildLog* log) {
  if (!fit) {
    log->warnings.push_back(
        "the stable points have no 3D reference (they are not the iBUG scheme's nose and eye "
        "corners), so the photos' directions come from factorization alone and yaw 0, pitch 0 "
        "is the direction of the first photo; add a 'reference:' to actor.yaml to fix the front");
    return;
  }
  actor->reference = fit->reference;
  for (size_t v = 0; v < found.size(); ++v) {
    const Pose& pose = fit->view_poses[v];
    char line[160];
    // Rounded first, so that a tiny negative angle does not print as -0.0.
    const auto tenth = [](double degrees) { return std::round(degrees * 10) / 10 + 0.0; };
    std::snprintf(line, sizeof line, ": yaw %.1f, pitch %.1f, roll %.1f%s", tenth(pose.yaw),
                  tenth(pose.pitch), tenth(pose.roll),
                  static_cast<int>(v) == fit->frontal_view ? " (taken as the front)" : "");
    log->lines.push_back(found[v].shape.name + line);
  }
}

void CheckExpressionCounts(const std::vector<PhotoInput>& photos) {
  std::map<std::string, int> count;
  for (const PhotoInput& photo : photos) ++count[photo.expression];
  for (const auto& [name, n] : count) {
    if (n < 2) {
      throw InputError("expression '" + name + "' has " + std::to_string(n) +
                       " photo; every expression needs at least two, from different "
                       "directions (give another as PHOTO:" +
                       name + ")");
    }
  }
}

void SetExpressions(const std::vector<PhotoInput>& photos, Actor* actor) {
  for (size_t i = 0; i < photos.size(); ++i) {
    int index = actor->ExpressionIndex(photos[i].expression);
    if (index < 0) {
      index = static_cast<int>(actor->expressions.size());
      actor->expressions.push_back(photos[i].expression);
    }
    actor->views[i].expression = index;
  }
}

void NameViewFiles(const std::vector<PhotoInput>& photos, Actor* actor) {
  std::set<std::string> used;
  for (size_t i = 0; i < photos.size(); ++i) {
    const std::string stem = fs::path(photos[i].path).stem().string();
    std::string name = stem;
    for (int k = 2; !used.insert(name).second; ++k) name = stem + "-" + std::to_string(k);
    actor->views[i].image_file = name + ".png";
    actor->views[i].points_file = name + ".pts";
    if (!actor->views[i].matte.empty()) actor->views[i].matte_file = name + ".matte.png";
  }
}

}  // namespace

Actor BuildActorFromPhotos(const std::vector<PhotoInput>& photos, const BuildOptions& options,
                           BuildLog* log, Actor* draft) {
  if (photos.empty()) throw InputError("no photos given; name at least two");
  CheckExpressionCounts(photos);
  std::unique_ptr<LandmarkDetector> detector;
  std::vector<FoundPhoto> found;
  for (const PhotoInput& photo : photos)
    found.push_back(FindPoints(photo, options, &detector, log));
  CheckPointCounts(found);
  Actor actor;
  actor.name = options.name;
  actor.point_count = static_cast<int>(found.front().points.rows());
  for (const FoundPhoto& f : found) {
    ActorView view;
    view.image = f.image;
    view.points = f.points;
    if (options.keep_mattes) view.matte = f.matte;
    actor.views.push_back(std::move(view));
  }
  SetExpressions(photos, &actor);
  NameViewFiles(photos, &actor);
  actor.triangles = ChooseMesh(found, options, log);
  actor.stable = ChosenStable(found, options);
  if (found.front().shape.ibug && actor.point_count == kPersonPointCount) {
    actor.silhouettes = PersonSilhouettes();
  }
  if (draft) *draft = actor;  // from here on a refusal can still show what was found

  std::vector<PhotoShape> shapes;
  for (const FoundPhoto& f : found) shapes.push_back(f.shape);
  const std::optional<PersonReference> person = FitPerson(found, actor);
  for (size_t v = 0; person && v < shapes.size(); ++v) shapes[v].yaw = person->view_poses[v].yaw;
  for (const Finding& finding : CheckPlausible(shapes)) {
    const std::string& name = photos[finding.photo].path;
    if (finding.error) throw InputError(FileLoc{name}, finding.message);
    log->warnings.push_back(name + ": " + finding.message);
  }
  ChooseReference(found, person, &actor, log);
  return actor;
}

}  // namespace omokage
