// WAV recordings through the reader of every recording (speech/audio_file.h): the RIFF
// chunks, every sample format, any header values.
#include "fuzz_input.h"
#include "speech/audio_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("take.wav", bytes);
  omokage::fuzz::ExpectOnlyInputErrors([&] {
    omokage::AudioInfo info;
    const std::vector<float> samples = omokage::ReadAudioMono(path, 16000, &info);
    const long long wanted =
        info.sample_rate > 0 ? (info.frames * 16000 + info.sample_rate / 2) / info.sample_rate : 0;
    if (static_cast<long long>(samples.size()) != wanted) std::abort();
  });
  return 0;
}
