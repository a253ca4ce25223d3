// Mesh files: one "a b c" triangle per line.
#include "actor/mesh_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  omokage::fuzz::ExpectOnlyInputErrors([&] { omokage::ParseMesh(text, "mesh.tri"); });
  return 0;
}
