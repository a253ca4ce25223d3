// Whole-file reading and all-or-nothing writing, for the actor's files and pictures.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace omokage {

/// The bytes of the file at `path`; InputError (naming the path) when it cannot be read.
std::string ReadWholeFile(const std::string& path);

/// Writes `bytes` to a temporary file beside `path`, then renames it onto `path`, so the
/// destination is either untouched or complete. A device or pipe at `path` (/dev/null, a
/// FIFO) is written into instead, and a symbolic link's target is written, not the link.
/// Failure when the disk refuses.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

/// A command's output file: InputError when `path` is one of the files the run has read
/// (util/output_guard.h), else WriteFileAtomically.
void WriteOutputFile(const std::string& path, const std::string& bytes);

/// Writes a command's output `image` (8-bit BGR or grey) so, as PNG or JPEG by
/// OutputImageFormat(path) (util/image_file.h): InputError when it names neither.
void WriteImageAtomically(const std::string& path, const cv::Mat& image);

}  // namespace omokage
