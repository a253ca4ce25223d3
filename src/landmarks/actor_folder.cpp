#include "landmarks/actor_folder.h"

#include <unistd.h>

#include <filesystem>

#include "actor/actor_file.h"
#include "util/error.h"

namespace omokage {
namespace fs = std::filesystem;

namespace {

fs::path Beside(const fs::path& dir, const std::string& what) {
  fs::path name = dir.filename();
  if (name.empty()) name = dir.parent_path().filename();  // "out/" -> "out"
  const fs::path parent = dir.filename().empty() ? dir.parent_path().parent_path()
                                                 : dir.parent_path();
  return parent / ("." + name.string() + "." + what + "-" + std::to_string(::getpid()));
}

// The checks `check` makes, on the actor as written (in the temporary folder): one that
// would not load is an error now, not once it is at the destination.
void CheckLoadable(const fs::path& written) {
  try {
    BuildFaceGeometry(LoadActor((written / "actor.yaml").string()));
  } catch (const InputError& e) {
    throw InputError("the actor would not load: " + e.detail());
  }
}

fs::path Target(const std::string& dir) {
  fs::path path(dir);
  if (path.filename().empty()) path = path.parent_path();
  return path;
}

}  // namespace

bool HoldsOnlyAnActor(const std::string& dir) {
  std::error_code ec;
  const fs::path target = Target(dir);
  if (!fs::is_regular_file(target / "actor.yaml", ec)) return false;
  for (const fs::directory_entry& entry : fs::directory_iterator(target, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    const bool actor_file =
        name == "actor.yaml" || name == "mesh.tri" || ext == ".png" || ext == ".pts";
    if (!actor_file || !entry.is_regular_file(ec) || entry.is_symlink(ec)) return false;
  }
  return !ec;
}

void CheckActorFolder(const std::string& dir, bool replace, const std::string& how_to_replace) {
  std::error_code ec;
  const fs::path target = Target(dir);
  if (target.empty()) throw InputError("-o wants a folder name");
  if (!fs::exists(target, ec)) return;
  if (!fs::is_directory(target, ec)) {
    throw InputError(FileLoc{dir}, "exists and is not a folder; choose another -o");
  }
  if (!replace && !fs::is_empty(target, ec)) {
    throw InputError(FileLoc{dir}, "the folder exists and is not empty; choose another folder or " +
                                       how_to_replace);
  }
}

void SaveActorFolder(const Actor& actor, const std::string& dir, bool replace) {
  CheckActorFolder(dir, replace);
  const fs::path target = Target(dir);
  const fs::path temp = Beside(target, "new"), old = Beside(target, "old");
  std::error_code ec;
  fs::remove_all(temp, ec);
  try {
    SaveActor(actor, temp.string());
    CheckLoadable(temp);
    if (fs::exists(target)) fs::rename(target, old);
    fs::rename(temp, target);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(temp, ec);
    if (!fs::exists(target, ec) && fs::exists(old, ec)) fs::rename(old, target, ec);
    throw Failure("cannot write the actor folder " + dir + ": " + e.code().message());
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  fs::remove_all(old, ec);
}

}  // namespace omokage
