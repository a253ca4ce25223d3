#include "actor/file_io.h"

#include <unistd.h>

#include <atomic>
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

namespace omokage {

std::string ReadWholeFile(const std::string& path) {
  CheckInputFile(path,
                 "check the path (a relative path is taken from the current folder, "
                 "or from the folder of the file that names it)");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(FileLoc{path}, std::string("cannot open: ") + std::strerror(errno) +
                                        "; check its permissions");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(FileLoc{path}, "read error; check the file and the disk");
  return text.str();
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
  static std::atomic<int> counter{0};
  // Beside the destination, so the rename stays on one file system; unique per process
  // and call, so parallel writers never share a temporary.
  const std::string temp = path + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter.fetch_add(1));
  std::FILE* out = std::fopen(temp.c_str(), "wb");
  if (!out) throw Failure("cannot write " + temp + ": " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed) {
    std::remove(temp.c_str());
    throw Failure("cannot write " + path + " (disk full?)");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw Failure("cannot rename " + temp + " to " + path + ": " + reason);
  }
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
