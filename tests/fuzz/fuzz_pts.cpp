// Feature-point files (.pts), with and without "nan" for points not marked.
#include "actor/pts_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("points.pts", bytes);
  const bool allow_nan = size > 0 && (data[0] & 1);
  omokage::fuzz::ExpectOnlyInputErrors([&] { omokage::LoadPts(path, allow_nan); });
  return 0;
}
