// Image files: reading photos and writing pictures, PNG and JPEG.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace omokage {

/// The picture in a PNG or JPEG file as 8-bit BGR: grey is spread over the three
/// channels, an alpha channel is dropped, 16-bit samples are scaled to 8 bits, and a
/// JPEG is turned upright as its EXIF orientation says. An empty Mat when the file is
/// missing, not such an image, damaged, or over 2^28 pixels: callers say which file and
/// why it was wanted.
cv::Mat ReadImageFile(const std::string& path);

/// The picture in a PNG or JPEG file's bytes, as ReadImageFile.
cv::Mat DecodeImage(const std::string& bytes);

/// Whether EncodeImage knows the format `path` names: .png, .jpg or .jpeg (any case).
bool IsImageFileName(const std::string& path);

/// The format a command writes its picture to `path` in, as EncodeImage takes it:
/// ".png", ".jpg" or ".jpeg" by the name (any case); for a name without one of those, a
/// device or pipe (a FIFO, /dev/stdout into a pipe) is ".png" and a symbolic link goes
/// by its target's name (/dev/stdout redirected to out.jpg is ".jpg"). Empty otherwise.
std::string OutputImageFormat(const std::string& path);

/// The bytes of 8-bit BGR or grey `image` in the format `path`'s extension names (or
/// `path` itself, such as ".png"); JPEG at quality 95, 4:4:4. BGRA (straight alpha) is
/// written as PNG only. Failure for other images or extensions.
std::string EncodeImage(const cv::Mat& image, const std::string& path);

}  // namespace omokage
