// Recorded speech in any audio file FFmpeg's libraries read: WAV, FLAC, MP3, Ogg Vorbis,
// Ogg Opus, M4A and more (docs/contract.md, "Speech").
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// What an audio file holds: its first audio stream as decoded.
struct AudioInfo {
  std::string format;   ///< the container (libavformat's name): "wav", "flac", "mp3", "ogg", "mov"
  std::string codec;    ///< the audio codec: "pcm_s16le", "flac", "mp3", "vorbis", "opus", "aac"
  int sample_rate = 0;  ///< Hz
  int channels = 0;
  long long frames = 0;  ///< samples per channel
  double Duration() const { return sample_rate > 0 ? double(frames) / sample_rate : 0; }
};

/// The longest recording, in seconds, and the longest all of a timeline's recordings
/// together: the voice is held in memory (docs/contract.md, "Speech"), and a line starts
/// before kMaxSpeechStart (speech_line.h), so a day-long timeline may still end talking.
inline constexpr double kMaxRecordingSeconds = 7200;

/// The audio file at `path` decoded from start to end without keeping the samples (little
/// memory), so `frames` is exact and damage anywhere in it is found now. Throws InputError
/// (no location: the caller knows where the file was named) naming the file and the fix
/// when it is missing, not a regular file, empty, larger than kMaxSoundFileBytes
/// (util/input_file.h), not audio libav reads, without an audio stream, damaged, changing
/// its rate or channels midway, or longer than kMaxRecordingSeconds.
AudioInfo ReadAudioInfo(const std::string& path);

/// What the file says of its audio stream without decoding it all: fast, but `frames` is
/// the container's own estimate (0 when it gives none). Same errors as ReadAudioInfo except
/// those that only decoding finds.
AudioInfo ReadAudioHeader(const std::string& path);

/// The first audio stream of `path` decoded, its channels averaged to mono and resampled
/// to `sample_rate` Hz by libswresample: llround(frames * sample_rate / info's rate) samples
/// in [-1, 1]. `info`, when not null, gets what ReadAudioInfo gives. Same errors.
std::vector<float> ReadAudioMono(const std::string& path, int sample_rate,
                                 AudioInfo* info = nullptr);

}  // namespace omokage
