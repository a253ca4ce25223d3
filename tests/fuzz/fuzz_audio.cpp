// Recordings in any container and codec libav reads (speech/audio_file.h): FLAC, MP3,
// Ogg Vorbis and Opus, M4A and A-law WAV seeds. The file has no extension, so the
// format comes from the bytes alone, as libavformat probes them.
#include "fuzz_input.h"
#include "speech/audio_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("take", bytes);
  omokage::fuzz::ExpectOnlyInputErrors([&] {
    omokage::AudioInfo info;
    const std::vector<float> samples = omokage::ReadAudioMono(path, 22050, &info);
    const long long wanted =
        info.sample_rate > 0 ? (info.frames * 22050 + info.sample_rate / 2) / info.sample_rate : 0;
    if (static_cast<long long>(samples.size()) != wanted) std::abort();
    for (const float s : samples) {
      if (!(s >= -1.0f && s <= 1.0f)) std::abort();
    }
  });
  return 0;
}
