#include "timeline/output_name.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "util/file_name.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

// Whether `name` holds something like a printf frame number: %d, %5d, %05d.
bool HasFrameNumber(const std::string& name) {
  for (size_t i = name.find('%'); i != std::string::npos; i = name.find('%', i + 1)) {
    size_t j = i + 1;
    while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
    if (j < name.size() && name[j] == 'd') return true;
  }
  return false;
}

}  // namespace

std::optional<FramePattern> ParseFramePattern(const std::string& path) {
  if (LowerExtension(fs::path(path).filename().string()) != ".png") return std::nullopt;
  return ParseNumberedName(path);
}

std::optional<FramePattern> ParseNumberedName(const std::string& path) {
  const fs::path p(path);
  const std::string name = p.filename().string();
  // A '%' in a folder's name would be a folder per frame: not a sequence we write.
  if (p.parent_path().string().find('%') != std::string::npos) return std::nullopt;
  FramePattern pattern;
  pattern.folder = p.parent_path().empty() ? "." : p.parent_path().string();
  std::string* text = &pattern.prefix;
  bool found = false;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') {
      *text += name[i];
      continue;
    }
    if (i + 1 < name.size() && name[i + 1] == '%') {
      *text += '%';
      ++i;
      continue;
    }
    // %[0][N]d: the zero flag is implied (frame numbers are never negative).
    size_t j = i + 1;
    if (j < name.size() && name[j] == '0') ++j;
    const size_t width_at = j;
    while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
    if (found || j >= name.size() || name[j] != 'd' || j - width_at > 1) return std::nullopt;
    pattern.digits = j > width_at ? std::max(1, name[width_at] - '0') : 1;
    found = true;
    text = &pattern.suffix;
    i = j;
  }
  if (!found) return std::nullopt;
  return pattern;
}

std::string FramePattern::FileName(int frame) const {
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < digits) {
    number.insert(0, static_cast<size_t>(digits) - number.size(), '0');
  }
  return prefix + number + suffix;
}

std::string FramePattern::Path(int frame) const {
  return (fs::path(folder) / FileName(frame)).string();
}

std::optional<OutputKind> OutputKindOfName(const std::string& path) {
  if (ParseFramePattern(path)) return OutputKind::kPngFrames;
  const std::string name = fs::path(path).filename().string();
  // A frame number in a video's name (out%03d.mp4) asks for a sequence render cannot
  // write; a '%' alone (100%.mp4) is only a character.
  if (HasFrameNumber(path)) return std::nullopt;
  const std::string ext = LowerExtension(path);
  if (ext == ".mp4") return OutputKind::kMp4;
  if (ext == ".mov") return OutputKind::kMov;
  if (ext == ".webm") return OutputKind::kWebm;
  return std::nullopt;
}

bool HasAlpha(OutputKind kind) { return kind != OutputKind::kMp4; }

}  // namespace omokage
