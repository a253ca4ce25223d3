#include "video/output_folder.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "util/error.h"
#include "util/output_guard.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

constexpr char kTempPrefix[] = ".omokage-frames.partial-";

// The process id in a temporary folder's name "<prefix><pid>-XXXXXX", else 0.
long OwnerOf(const std::string& name) {
  const std::string prefix = kTempPrefix;
  if (name.rfind(prefix, 0) != 0) return 0;
  const std::string rest = name.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash > 9 || rest.size() != dash + 7) return 0;
  if (rest.find_first_not_of("0123456789") != dash) return 0;
  return std::stol(rest.substr(0, dash));
}

// Temporary folders in `dir` whose process has died (SIGKILL, a power cut).
void RemoveStaleFolders(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = OwnerOf(it->path().filename().string());
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    if (it->is_directory(ignored) && !it->is_symlink(ignored)) fs::remove_all(it->path(), ignored);
  }
}

std::string MakeTempFolder(const fs::path& dir) {
  RemoveStaleFolders(dir);
  std::string pattern = (dir / (kTempPrefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw Failure("cannot create a temporary folder in " + dir.string() + ": " +
                  std::strerror(errno));
  }
  // mkdtemp makes it private (0700); renamed into place it is an ordinary folder.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(pattern.c_str(), 0777 & ~mask);
  return pattern;
}

fs::path ParentOf(const fs::path& folder) {
  return folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
}

}  // namespace

void CheckOutputFolder(const std::string& folder) {
  const fs::path p(folder);
  std::error_code ec;
  if (fs::is_directory(p, ec)) return;
  if (fs::exists(fs::symlink_status(p, ec))) {
    throw InputError(FileLoc{folder},
                     "is not a folder, so it cannot hold the frames; give "
                     "a folder (new or existing) in the name, e.g. " +
                         (ParentOf(p) / "frames/%05d.png").string());
  }
  if (!fs::is_directory(ParentOf(p), ec)) {
    throw InputError(FileLoc{folder}, "the folder " + ParentOf(p).string() +
                                          " does not exist; create it first or write elsewhere");
  }
}

OutputFolder::OutputFolder(std::string folder)
    : destination_(std::move(folder)), destination_existed_(fs::is_directory(destination_)) {
  temp_ = MakeTempFolder(destination_existed_ ? fs::path(destination_) : ParentOf(destination_));
}

OutputFolder::~OutputFolder() {
  if (!committed_) Discard();
}

std::string OutputFolder::TempPath(const std::string& name) const {
  return (fs::path(temp_) / name).string();
}

void OutputFolder::Commit(const std::vector<std::string>& names) {
  for (const std::string& name : names) CheckNotAnInput((fs::path(destination_) / name).string());
  std::error_code ec;
  // A new folder appears whole, in one rename.
  if (!destination_existed_ && !fs::exists(fs::symlink_status(destination_, ec))) {
    fs::rename(temp_, destination_, ec);
    if (!ec) {
      committed_ = true;
      return;
    }
  }
  for (const std::string& name : names) {
    fs::rename(TempPath(name), fs::path(destination_) / name, ec);
    if (ec) {
      throw Failure("cannot move the finished frame " + name + " into " + destination_ + ": " +
                    ec.message());
    }
  }
  committed_ = true;
  fs::remove(temp_, ec);
}

void OutputFolder::Discard() {
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

}  // namespace omokage
