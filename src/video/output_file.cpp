#include "video/output_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "util/error.h"

namespace omokage {

namespace fs = std::filesystem;

OutputFile::OutputFile(std::string destination) : destination_(std::move(destination)) {
  const fs::path dest(destination_);
  const fs::path name = dest.filename();
  temp_path_ = (dest.parent_path() / ("." + name.stem().string() + ".partial-" +
                                      std::to_string(::getpid()) + name.extension().string()))
                   .string();
}

OutputFile::~OutputFile() {
  if (!committed_) Discard();
}

void OutputFile::Commit() {
  std::error_code ec;
  fs::rename(temp_path_, destination_, ec);
  if (ec) {
    Discard();
    throw Failure("cannot move the finished file to " + destination_ + ": " + ec.message());
  }
  committed_ = true;
}

void OutputFile::Discard() { std::remove(temp_path_.c_str()); }

void CheckOutputPath(const std::string& path) {
  if (path.empty()) throw InputError("no output file; give one with -o OUT");
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    throw InputError(FileLoc{path}, "this is a folder; give a file name to write, e.g. " +
                                        (p / "out").string());
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(dir, ec)) {
    throw InputError(FileLoc{path}, "the folder " + dir.string() +
                                        " does not exist; create it first or write elsewhere");
  }
}

}  // namespace omokage
