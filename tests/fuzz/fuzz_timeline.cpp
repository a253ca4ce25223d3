// Timelines: the YAML reader, keyframes, easing, speech lines and video settings, and a
// sweep's section and the first of its variations.
#include <algorithm>

#include "fuzz_input.h"
#include "timeline/sweep.h"
#include "timeline/timeline.h"
#include "util/file_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("timeline.yaml", bytes);
  omokage::fuzz::ExpectOnlyInputErrors([&] {
    if (!omokage::IsSweepText(omokage::ReadWholeFile(path)))
      return (void)omokage::LoadTimeline(path);
    const omokage::Sweep sweep = omokage::LoadSweep(path);
    for (int k = 0; k < std::min(sweep.count, 3); ++k) omokage::MakeVariation(sweep, k);
  });
  return 0;
}
