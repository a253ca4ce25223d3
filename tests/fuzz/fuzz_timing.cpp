// Timing files of recorded speech: hand-made "SECONDS SYMBOL" lines, Rhubarb Lip Sync's
// TSV and JSON, Moho switch files (docs/mouth-cues.md), against a WAV's length.
#include "fuzz_input.h"
#include "speech/timing_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  // The name chooses a format by extension; ".txt" leaves it to the content, so every
  // reader is reached both ways.
  static const char* const kNames[] = {"take.txt", "take.tsv", "take.json", "take.dat"};
  const std::string path = omokage::fuzz::WriteInput(kNames[size % 4], bytes);
  // The length of the recording the entries must fit in: 0.1 s to a few minutes; a Moho
  // file's frame rate, 1 to 100.
  const uint8_t last = size > 0 ? data[size - 1] : 0;
  const double wav_seconds = 0.1 + last * 1.5;
  const double fps = 1 + last % 100;
  omokage::fuzz::ExpectOnlyInputErrors([&] { omokage::ReadTimingFile(path, wav_seconds, fps); });
  return 0;
}
