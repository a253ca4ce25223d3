// Per-frame data of a render (`render --data FILE`): for every frame what it shows —
// pose, expression weights, the speech being spoken — and every feature point the frame
// was drawn from, in output pixels, with whether the frame shows it. On the built-in
// synthetic actor it can carry the true projections of the actor's 3D points too.
// Schema: docs/frame-data.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "video/subtitle_stream.h"

namespace omokage {

/// The version written in every data file's header row (docs/frame-data.md).
inline constexpr const char* kFrameDataFormat = "omokage-frame-data/3";

struct FrameData {
  int frame = 0;            ///< timeline frame index
  double time = 0;          ///< seconds, timeline time (frame / fps)
  FrameState state;         ///< pose, weights (the actor's expression order), framing
  Eigen::MatrixX2d points;  ///< #P by 2, output pixels: exactly the engine's
  std::vector<bool> shown;  ///< #P: inside the frame, drawn and no nearer part over it
  /// [x0, y0, x1, y1], output pixels, clipped to the frame (0..width, 0..height); empty
  /// when none of it is inside. The face's: around its own points (FacePointsOf) on the
  /// triangles the frame draws. The person's: around every drawn triangle, outline and
  /// body included (docs/frame-data.md).
  std::vector<double> face_box, person_box;
  std::string speech;            ///< the text of the line being spoken, empty when silent
  std::string phoneme;           ///< its phoneme at this time (espeak-ng mnemonic), or empty
  Eigen::MatrixX2d true_points;  ///< #P by 2 on the synthetic actor with truth, else empty
};

/// Frame `frame`'s data; `with_truth` adds the true projections when the timeline's actor
/// is builtin:synthetic (InputError otherwise). `spoken` is SpokenLines(frames)
/// (render/subtitles.h), made once for all frames.
FrameData FrameDataAt(const FrameRenderer& frames, int frame, bool with_truth,
                      const std::vector<SubtitleCue>& spoken);

/// Whether `path` names a data file: .jsonl or .csv (any case).
bool IsFrameDataFileName(const std::string& path);

/// Writes frames [first, end) to `path`, JSON Lines or CSV by its extension (a header
/// row, then one row per frame), through a temporary file renamed into place. Memory
/// does not grow with the number of frames. InputError on a bad name, Failure when the
/// folder cannot be written.
void WriteFrameData(const FrameRenderer& frames, int first, int end, const std::string& path,
                    bool with_truth);

}  // namespace omokage
