// SaveActor and BuildFaceGeometry.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>

#include "actor/actor_file.h"
#include "actor/mesh_file.h"
#include "actor/pts_file.h"
#include "util/file_io.h"
#include "util/image_file.h"

namespace omokage {
namespace fs = std::filesystem;

namespace {

// A file name part made only of letters, digits, '-' and '_'.
std::string SafeStem(const std::string& text) {
  std::string stem;
  for (unsigned char c : text) stem += std::isalnum(c) || c == '-' || c == '_' ? char(c) : '_';
  return stem.empty() ? "view" : stem;
}

// `wanted` when it stays inside the actor's folder, else `fallback`.
std::string InsideName(const std::string& wanted, const std::string& fallback) {
  if (wanted.empty()) return fallback;
  const fs::path path = fs::path(wanted).lexically_normal();
  if (path.is_absolute() || path.empty() || *path.begin() == "..") return fallback;
  return path.generic_string();
}

struct ViewFiles {
  std::string image, points, matte;
};

std::vector<ViewFiles> ViewFileNames(const Actor& actor) {
  std::vector<ViewFiles> names;
  std::map<int, int> per_expression;
  for (const ActorView& view : actor.views) {
    const int k = per_expression[view.expression]++;
    const std::string& expression =
        view.expression >= 0 && view.expression < static_cast<int>(actor.expressions.size())
            ? actor.expressions[view.expression]
            : "view";
    const std::string stem = SafeStem(expression) + "-" + std::to_string(k);
    const std::string image = InsideName(view.image_file, stem + ".png");
    const std::string matte = fs::path(image).replace_extension(".matte.png").generic_string();
    names.push_back({image, InsideName(view.points_file, stem + ".pts"),
                     view.matte.empty() ? "" : InsideName(view.matte_file, matte)});
  }
  return names;
}

void WriteInside(const fs::path& dir, const std::string& name, const std::string& bytes) {
  const fs::path path = dir / name;
  fs::create_directories(path.parent_path());
  WriteFileAtomically(path.string(), bytes);
}

std::string ManifestText(const Actor& actor, const std::vector<ViewFiles>& files) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "omokage-actor/1";
  out << YAML::Key << "name" << YAML::Value << (actor.name.empty() ? "actor" : actor.name);
  out << YAML::Key << "points" << YAML::Value << actor.point_count;
  out << YAML::Key << "triangles" << YAML::Value << "mesh.tri";
  out << YAML::Key << "stable" << YAML::Value << YAML::Flow << actor.stable;
  if (actor.reference) {
    out << YAML::Key << "reference" << YAML::Value << YAML::BeginMap;
    for (size_t s = 0; s < actor.stable.size(); ++s) {
      const Eigen::RowVector3d q = actor.reference->row(s);
      out << YAML::Key << actor.stable[s] << YAML::Value << YAML::Flow
          << std::vector<double>{q[0], q[1], q[2]};
    }
    out << YAML::EndMap;
  }
  if (!actor.silhouettes.empty()) {
    out << YAML::Key << "outline" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "head" << YAML::Value << YAML::Flow << actor.silhouettes.head;
    out << YAML::Key << "body" << YAML::Value << YAML::Flow << actor.silhouettes.body;
    out << YAML::EndMap;
  }
  out << YAML::Key << "views" << YAML::Value << YAML::BeginSeq;
  for (size_t i = 0; i < actor.views.size(); ++i) {
    out << YAML::BeginMap << YAML::Key << "image" << YAML::Value << files[i].image;
    out << YAML::Key << "points" << YAML::Value << files[i].points;
    out << YAML::Key << "expression" << YAML::Value
        << actor.expressions.at(actor.views[i].expression);
    if (!files[i].matte.empty()) out << YAML::Key << "matte" << YAML::Value << files[i].matte;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (!out.good()) throw Failure("cannot write the actor manifest: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace

void SaveActor(const Actor& actor, const std::string& dir) {
  if (actor.reference &&
      actor.reference->rows() != static_cast<Eigen::Index>(actor.stable.size())) {
    throw Failure("actor reference has " + std::to_string(actor.reference->rows()) + " rows for " +
                  std::to_string(actor.stable.size()) + " stable points");
  }
  const std::vector<ViewFiles> files = ViewFileNames(actor);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Failure("cannot create folder " + dir + ": " + ec.message());
  for (size_t i = 0; i < actor.views.size(); ++i) {
    const ActorView& view = actor.views[i];
    if (view.image.empty()) throw Failure("view " + std::to_string(i) + " has no image to save");
    WriteInside(dir, files[i].image, EncodeImage(view.image, ".png"));
    WriteInside(dir, files[i].points, FormatPts(view.points));
    if (!files[i].matte.empty()) WriteInside(dir, files[i].matte, EncodeImage(view.matte, ".png"));
  }
  WriteInside(dir, "mesh.tri", FormatMesh(actor.triangles));
  WriteInside(dir, "actor.yaml", ManifestText(actor, files));
}

FaceGeometry BuildFaceGeometry(const Actor& actor) {
  try {
    return FaceGeometry(GeometryInputOf(actor));
  } catch (const InputError& e) {
    // The engine cannot know the file; point at the part of the manifest concerned.
    const bool about_views = e.detail().find("view") != std::string::npos ||
                             e.detail().find("direction") != std::string::npos;
    FileLoc loc = about_views ? actor.views_loc : actor.stable_loc;
    if (loc.file.empty()) loc.file = actor.manifest_file;
    if (loc.file.empty()) throw;
    throw e.WithFileIfMissing(loc);
  }
}

}  // namespace omokage
