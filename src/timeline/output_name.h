// What `render` writes follows from the output's name (docs/contract.md, "Outputs"): the
// container and codec, and whether the frames carry the person's matte as alpha.
#pragma once

#include <optional>
#include <string>

namespace omokage {

enum class OutputKind {
  kMp4,        ///< .mp4: H.264 in yuv420p, AAC voice
  kMov,        ///< .mov: ProRes 4444 with alpha, AAC voice
  kWebm,       ///< .webm: VP9 with alpha, Opus voice
  kPngFrames,  ///< NAME%05d.png: one RGBA PNG per frame, no sound
};

/// The kind a name asks for (the extension in any case), or nullopt for any other name.
/// A name with a printf-style frame number is a PNG sequence; its number must be in the
/// file's name (not a folder's) and the name must end in .png.
std::optional<OutputKind> OutputKindOfName(const std::string& path);

/// Whether the output's frames have an alpha channel (the person's matte).
bool HasAlpha(OutputKind kind);

/// The names render takes, for messages.
inline constexpr char kOutputNames[] =
    ".mp4 (H.264), .mov (ProRes 4444 with alpha), .webm (VP9 with alpha), or a numbered "
    "PNG name such as frames/%05d.png (RGBA)";

/// A PNG sequence's name split at its frame number: the file of frame n is
/// folder / (prefix + n written with at least `digits` digits, zero-padded + suffix).
struct FramePattern {
  std::string folder;  ///< "." when the name has none
  std::string prefix, suffix;
  int digits = 1;

  std::string FileName(int frame) const;  ///< the file's name in `folder`
  std::string Path(int frame) const;      ///< folder / FileName
};

/// The pattern of a kPngFrames name: one %d, %Nd or %0Nd (N up to 9) in the file's name;
/// `%%` is a literal '%'. nullopt for any other name.
std::optional<FramePattern> ParseFramePattern(const std::string& path);
/// The same for a name of any extension (a sweep's numbered videos and data files).
std::optional<FramePattern> ParseNumberedName(const std::string& path);

}  // namespace omokage
