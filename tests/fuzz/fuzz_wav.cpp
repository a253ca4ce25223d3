// WAV recordings: the RIFF chunks, every sample format, any header values.
#include "fuzz_input.h"
#include "speech/wav_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("take.wav", bytes);
  omokage::fuzz::ExpectOnlyInputErrors([&] {
    omokage::WavInfo info;
    const std::vector<float> samples = omokage::ReadWavMono(path, &info);
    if (static_cast<long long>(samples.size()) != info.frames) std::abort();
  });
  return 0;
}
