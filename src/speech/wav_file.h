// WAV (RIFF) files written for tests and tools; recordings are read by audio_file.h.
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// Writes mono 16-bit PCM (clipped to [-1, 1]), through a temporary file beside `path`.
/// Throws Failure when it cannot write.
void WriteWavMono(const std::string& path, const std::vector<float>& samples, int sample_rate);

}  // namespace omokage
