// Timing files of recorded speech: "SECONDS SYMBOL" lines against a WAV's length.
#include "fuzz_input.h"
#include "speech/timing_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("take.txt", bytes);
  // The length of the recording the entries must fit in: 0.1 s to a few minutes.
  const double wav_seconds = 0.1 + (size > 0 ? data[size - 1] : 0) * 1.5;
  omokage::fuzz::ExpectOnlyInputErrors([&] { omokage::ReadTimingFile(path, wav_seconds); });
  return 0;
}
