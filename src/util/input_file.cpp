#include "util/input_file.h"

#include <filesystem>

#include "util/error.h"
#include "util/output_guard.h"

namespace omokage {

void CheckInputFile(const std::string& path, const std::string& missing_hint) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    throw InputError(FileLoc{path}, "no such file; " + missing_hint);
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(FileLoc{path}, "is a folder, not a file; give the file's path");
  }
  NoteInputFile(path);
}

}  // namespace omokage
