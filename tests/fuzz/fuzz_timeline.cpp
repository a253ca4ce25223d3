// Timelines: the YAML reader, keyframes, easing, speech lines and video settings.
#include "fuzz_input.h"
#include "timeline/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("timeline.yaml", bytes);
  omokage::fuzz::ExpectOnlyInputErrors([&] { omokage::LoadTimeline(path); });
  return 0;
}
