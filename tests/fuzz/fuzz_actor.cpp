// Actor manifests: the YAML, the views, expressions, stable points, reference and the
// inline mesh, then the geometry engine's checks, as `omokage check ACTOR.yaml` runs
// them. The manifest is fuzzed; the files it may name (two photos, their points, a
// mesh) are written once, so that a manifest naming them gets past loading.
#include <opencv2/core.hpp>

#include "actor/actor_file.h"
#include "fuzz_input.h"
#include "util/image_file.h"

namespace {

// Six points of a small rigid shape seen from yaw -20 and +20 degrees.
constexpr const char* kLeftPoints =
    "9.166 10.000\n24.202 10.000\n13.948 16.000\n10.362 23.000\n21.638 23.000\n17.368 6.000\n";
constexpr const char* kRightPoints =
    "7.798 10.000\n22.834 10.000\n18.052 16.000\n10.362 23.000\n21.638 23.000\n14.632 6.000\n";

std::string Pts(const char* points) {
  return std::string("version: 1\nn_points: 6\n{\n") + points + "}\n";
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using omokage::fuzz::WriteInput;
  const cv::Mat photo(32, 32, CV_8UC3, cv::Scalar(90, 120, 160));
  WriteInput("left.png", omokage::EncodeImage(photo, "left.png"));
  WriteInput("right.png", omokage::EncodeImage(photo, "right.png"));
  WriteInput("left.pts", Pts(kLeftPoints));
  WriteInput("right.pts", Pts(kRightPoints));
  WriteInput("mesh.tri", "0 2 1\n0 3 2\n2 3 4\n1 2 4\n0 1 5\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = omokage::fuzz::WriteInput("actor.yaml", bytes);
  omokage::fuzz::ExpectOnlyInputErrors([&] {
    const omokage::Actor actor = omokage::LoadActor(path);
    omokage::BuildFaceGeometry(actor);
  });
  return 0;
}
