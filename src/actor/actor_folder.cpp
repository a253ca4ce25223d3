#include "actor/actor_folder.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "actor/actor_file.h"
#include "util/error.h"
#include "util/file_io.h"

namespace omokage {
namespace fs = std::filesystem;

namespace {

fs::path Beside(const fs::path& dir, const std::string& what) {
  fs::path name = dir.filename();
  if (name.empty()) name = dir.parent_path().filename();  // "out/" -> "out"
  const fs::path parent =
      dir.filename().empty() ? dir.parent_path().parent_path() : dir.parent_path();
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
  if (!fs::is_regular_file(target / "actor.yaml", ec) &&
      !fs::is_regular_file(target / kDraftMarker, ec)) {
    return false;
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(target, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    const bool actor_file = name == "actor.yaml" || name == "mesh.tri" || name == kDraftMarker ||
                            ext == ".png" || ext == ".pts";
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
  if (fs::is_empty(target, ec)) return;
  if (!replace) {
    throw InputError(FileLoc{dir}, "the folder exists and is not empty; choose another folder or " +
                                       how_to_replace);
  }
  if (!HoldsOnlyAnActor(dir)) {
    throw InputError(FileLoc{dir},
                     "the folder holds files other than an actor's, which replacing "
                     "it would delete; choose another folder");
  }
}

void CheckNotInside(const std::string& dir, const std::vector<std::string>& inputs) {
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(Target(dir), ec);
  if (ec) return;
  for (const std::string& input : inputs) {
    const fs::path path = fs::weakly_canonical(input, ec);
    if (ec) continue;
    const auto [end, rest] = std::mismatch(target.begin(), target.end(), path.begin(), path.end());
    if (end == target.end() && rest != path.end()) {
      throw InputError(FileLoc{input}, "is inside the output folder " + dir +
                                           ", which the build replaces; write the actor to "
                                           "another folder");
    }
  }
}

namespace {

// Writes a folder by `write` into a temporary folder beside `dir`, then renames it onto
// `dir` (moving an old one aside first): `dir` is either as before or complete.
template <typename Write>
void ReplaceFolder(const std::string& dir, bool replace, Write write) {
  CheckActorFolder(dir, replace);
  const fs::path target = Target(dir);
  const fs::path temp = Beside(target, "new"), old = Beside(target, "old");
  std::error_code ec;
  fs::remove_all(temp, ec);
  try {
    write(temp);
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

}  // namespace

void SaveActorFolder(const Actor& actor, const std::string& dir, bool replace) {
  ReplaceFolder(dir, replace, [&](const fs::path& temp) {
    SaveActor(actor, temp.string());
    CheckLoadable(temp);
  });
}

void SaveDraftFolder(const Actor& draft, const std::string& sheet, const std::string& reason,
                     const std::string& dir, bool replace) {
  ReplaceFolder(dir, replace, [&](const fs::path& temp) {
    SaveActor(draft, temp.string());
    fs::remove(temp / "actor.yaml");
    WriteFileAtomically((temp / kDraftSheet).string(), sheet);
    WriteFileAtomically((temp / kDraftMarker).string(), reason + "\n");
  });
}

}  // namespace omokage
