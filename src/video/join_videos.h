// Pieces of one video, rendered apart (`render --frames A:B`), joined into one file
// without re-encoding: their packets are copied one piece after another, each piece's
// timestamps moved on by the length of the pieces before it.
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// Joins `pieces` (MP4 or MOV files with the same streams and encoder settings, in
/// order) into `output` (.mp4 or .mov), through a temporary file renamed into place.
/// InputError when a piece cannot be read or differs from the first (the streams, their
/// codecs, sizes and rates, the encoder's headers); Failure when the output cannot be
/// written. Each piece's voice starts with the encoder's priming, which overlaps the
/// end of the piece before; those packets are left out.
void JoinVideos(const std::vector<std::string>& pieces, const std::string& output);

}  // namespace omokage
