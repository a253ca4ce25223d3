// Photos for the landmark tests: a real photo that a Debian package ships, simple
// transforms of it (mirror, rotation) that keep a face findable, and the synthetic
// actor's views from several directions. Header-only: the test
// build compiles *_test.cpp files only.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "../common/run_omokage.h"
#include "../common/temp_dir.h"
#include "util/image_file.h"

namespace omokage::testing {

/// scikit-image's "astronaut" sample (Eileen Collins, 512 by 512), from the Debian
/// package python3-skimage (tools/install-deps.sh installs it).
inline constexpr const char* kAstronautPhoto =
    "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";

/// The photo (BGR); fails the calling test when the package is missing.
inline cv::Mat AstronautPhoto() {
  const cv::Mat image = ReadImageFile(kAstronautPhoto);
  EXPECT_FALSE(image.empty()) << kAstronautPhoto
                              << " is missing: run tools/install-deps.sh (python3-skimage)";
  return image;
}

/// `image` mirrored left to right.
inline cv::Mat Mirrored(const cv::Mat& image) {
  cv::Mat out;
  cv::flip(image, out, 1);
  return out;
}

/// `image` turned by `degrees` (positive: counter-clockwise on screen) about its centre,
/// borders replicated.
inline cv::Mat Rotated(const cv::Mat& image, double degrees) {
  const cv::Mat turn = cv::getRotationMatrix2D(
      cv::Point2f((image.cols - 1) / 2.0f, (image.rows - 1) / 2.0f), degrees, 1.0);
  cv::Mat out;
  cv::warpAffine(image, out, turn, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

/// Writes the synthetic actor's true view at (yaw, pitch) to `path` (512 by 512), as
/// `omokage actor synth --truth` makes it: a face seen from a real direction, which a
/// set of photos needs (turning a photo in its plane does not change the direction).
/// Fails the calling test when it cannot.
inline void WriteSyntheticView(const std::string& path, int yaw, int pitch = 0);

/// The exit status of the shell command line `command` (RunShell), its stderr in `*err`
/// when given: for the many checks here that want the status and, on failure, stderr.
inline int ShellStatus(const std::string& command, std::string* err = nullptr) {
  const CommandResult run = RunShell(command);
  if (err) *err = run.err;
  return run.status;
}

inline void WriteSyntheticView(const std::string& path, int yaw, int pitch) {
  std::string err;
  const std::string pose = "--yaw " + std::to_string(yaw) + " --pitch " + std::to_string(pitch);
  EXPECT_EQ(ShellStatus(
                std::string(OMOKAGE_BINARY) + " actor synth --truth " + pose + " -o " + path, &err),
            0)
      << err;
}

}  // namespace omokage::testing
