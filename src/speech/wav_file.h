// WAV (RIFF) files: the recorded speech of a timeline.
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// What a WAV file's header says.
struct WavInfo {
  int sample_rate = 0;  ///< Hz
  int channels = 0;
  int bits = 0;           ///< bits per sample: 8, 16, 24 or 32
  bool is_float = false;  ///< 32-bit IEEE float samples, else integer PCM
  long long frames = 0;   ///< samples per channel
  double Duration() const { return sample_rate > 0 ? double(frames) / sample_rate : 0; }
};

/// Reads the header of the WAV file at `path`. Throws InputError (no location: the
/// caller knows where the file was named) when it is missing, unreadable or not PCM
/// 8/16/24/32-bit or 32-bit float.
WavInfo ReadWavInfo(const std::string& path);

/// Reads the whole file as mono samples #S in [-1, 1] (channels averaged); `info` gets
/// the header when not null. Same errors as ReadWavInfo.
std::vector<float> ReadWavMono(const std::string& path, WavInfo* info = nullptr);

/// Writes mono 16-bit PCM (clipped to [-1, 1]), through a temporary file beside `path`.
/// Throws Failure when it cannot write.
void WriteWavMono(const std::string& path, const std::vector<float>& samples, int sample_rate);

}  // namespace omokage
