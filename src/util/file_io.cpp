#include "util/file_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "util/error.h"
#include "util/image_file.h"
#include "util/input_file.h"
#include "util/output_guard.h"
#include "util/temp_file.h"

namespace omokage {

std::string ReadWholeFile(const std::string& path) {
  return ReadInputFile(path, kMaxTextFileBytes,
                       "check the path (a relative path is taken from the current folder, "
                       "or from the folder of the file that names it)");
}

namespace {

// Writes `bytes` into the device or pipe at `path` itself (a rename would replace it).
void WriteInto(const std::string& path, const std::string& bytes) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) throw Failure("cannot write " + path + ": " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  if (std::fclose(out) != 0 || !written) throw Failure("cannot write " + path);
}

}  // namespace

void WriteFileAtomically(const std::string& given, const std::string& bytes) {
  if (IsSpecialFile(given)) return WriteInto(given, bytes);
  const std::string path = RenameTarget(given);
  const std::filesystem::path p(path);
  // Beside the destination, so the rename stays on one file system.
  const std::string temp = CreateTempFile(p.parent_path().string(), p.filename().string());
  std::FILE* out = std::fopen(temp.c_str(), "wb");
  if (!out) {
    const std::string reason = std::strerror(errno);
    RemoveTempFile(temp);
    throw Failure("cannot write " + temp + ": " + reason);
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed) {
    RemoveTempFile(temp);
    throw Failure("cannot write " + path + " (disk full?)");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    RemoveTempFile(temp);
    throw Failure("cannot rename " + temp + " to " + path + ": " + reason);
  }
  ForgetTempFile(temp);
}

void WriteOutputFile(const std::string& path, const std::string& bytes) {
  CheckNotAnInput(path);
  WriteFileAtomically(path, bytes);
}

void WriteImageAtomically(const std::string& path, const cv::Mat& image) {
  const std::string format = OutputImageFormat(path);
  if (format.empty()) {
    throw InputError(FileLoc{path}, "cannot write images of this type; give a .png or .jpg name");
  }
  WriteOutputFile(path, EncodeImage(image, format));
}

}  // namespace omokage
