#include "util/output_file.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "util/error.h"
#include "util/output_guard.h"
#include "util/temp_file.h"

namespace omokage {

namespace fs = std::filesystem;

OutputFile::OutputFile(std::string destination)
    : into_special_(IsSpecialFile(destination)),
      destination_(into_special_ ? destination : RenameTarget(destination)) {
  const fs::path dest(destination_);
  const fs::path name = dest.filename();
  // A device or pipe is copied into at the end, so its temporary file need not be beside
  // it (nor in /dev).
  const fs::path dir = into_special_ ? fs::temp_directory_path() : dest.parent_path();
  temp_path_ = CreateTempFile(dir.string(), name.string());
}

OutputFile::~OutputFile() {
  if (!committed_) Discard();
}

namespace {

// Copies the finished file into the device or pipe at `destination` (a rename would
// replace it with a regular file).
void CopyInto(const std::string& finished, const std::string& destination) {
  std::FILE* in = std::fopen(finished.c_str(), "rb");
  std::FILE* out = in ? std::fopen(destination.c_str(), "wb") : nullptr;
  bool ok = in && out;
  char buffer[1 << 16];
  for (size_t n; ok && (n = std::fread(buffer, 1, sizeof buffer, in)) > 0;) {
    ok = std::fwrite(buffer, 1, n, out) == n;
  }
  if (in) ok = !std::ferror(in) && std::fclose(in) == 0 && ok;
  if (out) ok = std::fclose(out) == 0 && ok;
  if (!ok) throw Failure("cannot write the finished file into " + destination);
}

}  // namespace

void OutputFile::Commit() {
  CheckNotAnInput(destination_);
  if (into_special_) {
    CopyInto(temp_path_, destination_);
    Discard();
    committed_ = true;
    return;
  }
  std::error_code ec;
  fs::rename(temp_path_, destination_, ec);
  if (ec) {
    Discard();
    throw Failure("cannot move the finished file to " + destination_ + ": " + ec.message());
  }
  ForgetTempFile(temp_path_);
  committed_ = true;
}

void OutputFile::Discard() { RemoveTempFile(temp_path_); }

void CheckOutputPath(const std::string& path) {
  if (path.empty()) throw InputError("no output file; give one with -o OUT");
  CheckNotAnInput(path);
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    throw InputError(FileLoc{path},
                     "this is a folder; give a file name to write, e.g. " + (p / "out").string());
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(dir, ec)) {
    throw InputError(FileLoc{path}, "the folder " + dir.string() +
                                        " does not exist; create it first or write elsewhere");
  }
}

}  // namespace omokage
