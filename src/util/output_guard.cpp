#include "util/output_guard.h"

#include <sys/stat.h>

#include <filesystem>
#include <mutex>
#include <set>
#include <system_error>
#include <utility>

#include "util/error.h"

namespace omokage {
namespace {

// Files are compared by device and inode, which every name of a file shares.
using FileId = std::pair<dev_t, ino_t>;

std::mutex& InputsMutex() {
  static std::mutex mutex;
  return mutex;
}
std::set<FileId>& Inputs() {
  static std::set<FileId> inputs;
  return inputs;
}

bool IdOf(const std::string& path, FileId& id) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return false;
  id = {info.st_dev, info.st_ino};
  return true;
}

}  // namespace

void NoteInputFile(const std::string& path) {
  FileId id;
  if (!IdOf(path, id)) return;
  std::lock_guard lock(InputsMutex());
  Inputs().insert(id);
}

void CheckNotAnInput(const std::string& path) {
  FileId id;
  if (!IdOf(path, id)) return;
  std::lock_guard lock(InputsMutex());
  if (Inputs().count(id)) {
    throw InputError(FileLoc{path},
                     "this file is one of the inputs; writing here would destroy it. Give "
                     "another output path");
  }
}

std::string RenameTarget(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path at(path);
  std::error_code ec;
  // Link by link (the last may point at a file yet to be written), as the kernel would,
  // within its limit of 40.
  for (int links = 0; links < 40 && fs::is_symlink(at, ec); ++links) {
    const fs::path target = fs::read_symlink(at, ec);
    if (ec) return path;
    at = target.is_absolute() ? target : at.parent_path() / target;
  }
  return at.lexically_normal().string();
}

bool IsSpecialFile(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode);
}

}  // namespace omokage
