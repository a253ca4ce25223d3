// omokage actor points PHOTO -o PHOTO.pts [--ibug68]: the feature points of the face in
// one photo, found as `actor build` finds them, so that a photo can be a --sample of an
// actor built from photos.
#include <cstdio>
#include <iostream>
#include <string>

#include "actor/pts_file.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/person_outline.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"
#include "util/input_file.h"
#include "util/output_file.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage actor points PHOTO -o PHOTO.pts [--ibug68] [--model FILE]\n"
    "\n"
    "Finds the face in a photo (PNG or JPEG) and writes its feature points as an iBUG .pts\n"
    "file, in the photo's pixels: dlib's 68 points, the 15-point forehead arc and the 32\n"
    "points of the person's outline (traced on the photo's matte) after them, the 115\n"
    "points of an actor made by 'omokage actor build'. Give the file to 'frame' or\n"
    "'points' as --sample to show that actor at the photo's direction. With several faces\n"
    "in the photo the largest is used (with a warning). With --ibug68, written beside the\n"
    "photo under its name (photo.png -> photo.pts), it is what 'actor build' reads instead\n"
    "of finding the points again: correct a point by editing its row (row k after the '{'\n"
    "is point k), then build.\n"
    "\n"
    "  -o, --output FILE   the .pts file to write\n"
    "  --ibug68            write dlib's 68 points only (the iBUG 300-W scheme)\n"
    "  --model FILE        dlib shape model (default: "
    "/usr/share/dlib/"
    "shape_predictor_68_face_landmarks.dat)\n";

// The photo as 8-bit BGR; InputError naming it when it is missing or not a picture.
cv::Mat ReadPhoto(const std::string& path) {
  CheckInputFile(path, "check the photo's path");
  const cv::Mat image = ReadImageFile(path);
  if (image.empty()) {
    throw InputError(FileLoc{path}, "cannot read the photo; give a PNG or JPEG file");
  }
  return image;
}

// Where the points go: not a folder, not the photo, not a name that promises a picture.
void CheckPointsOutput(const std::string& path) {
  CheckOutputPath(path);
  if (IsImageFileName(path)) {
    throw InputError(FileLoc{path},
                     "this names a picture, but the points are written as a "
                     ".pts text file; give a name ending in .pts");
  }
}

}  // namespace

int RunActorPoints(const Args& args) {
  const ParsedArgs parsed =
      ParseArgs("actor points", args, {"output", "model"}, {"help", "ibug68"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.size() != 1) {
    throw InputError("actor points: give exactly one photo (see 'omokage actor points --help')");
  }
  const auto output = parsed.Get("output");
  if (!output) {
    throw InputError("actor points: -o PHOTO.pts is missing (see 'omokage actor points --help')");
  }
  const std::string& photo = parsed.positional[0];
  const cv::Mat image = ReadPhoto(photo);
  CheckPointsOutput(*output);  // after the photo is noted as an input, before the slow part
  const LandmarkDetector detector(parsed.Get("model").value_or(kDefaultShapeModel));
  const FaceDetection face = detector.Detect(image, photo);
  if (face.faces_found > 1) {
    Warn(photo + ": " + std::to_string(face.faces_found) + " faces found; the largest is used");
  }
  const bool ibug68 = parsed.Has("ibug68");
  const Eigen::MatrixX2d points =
      ibug68 ? face.points : AddPersonOutline(image, ExtendIbugPoints(face.points));
  WriteOutputFile(*output, FormatPts(points));
  std::cerr << "omokage: wrote " << *output << ": " << points.rows() << " points"
            << (ibug68 ? " (iBUG 68)" : " (iBUG 68, the forehead arc and the person's outline)")
            << " of " << photo << "\n";
  return 0;
}

}  // namespace omokage
