#include "util/file_name.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace omokage {

std::string LowerExtension(const std::string& path) {
  const std::filesystem::path name = std::filesystem::path(path).filename();
  std::string ext = name.extension().empty() ? name.string() : name.extension().string();
  if (ext.empty() || ext[0] != '.') return "";
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace omokage
