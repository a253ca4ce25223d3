// A disk cache of the synthetic actor's photos and their points, so that every process
// does not render them again (rendering the 24 default photos costs seconds, building the
// head model for their points 0.1 s; reading them, milliseconds).
//
// Files live in <cache>/synthetic-<build id>/, where <cache> is $OMOKAGE_CACHE_DIR,
// else $XDG_CACHE_HOME/omokage, else ~/.cache/omokage. The folder is keyed by the
// program's ELF build id, so a rebuilt renderer never reads an older one's photos.
// OMOKAGE_CACHE_DIR=off turns the cache off. Every failure (no build id, no home, a
// read-only disk, a damaged file) just means a cache miss: the photo is rendered.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace omokage::synthetic {

/// The image cached under `key` (a file-name-safe string naming everything the image
/// depends on besides the program), or render() stored under it. Thread-safe; a cached
/// image is pixel-identical to what render() returned when it was stored.
cv::Mat CachedPhoto(const std::string& key, const std::function<cv::Mat()>& render);

/// The matrices cached under `key`, or compute() stored under it; the same rules.
/// Values read back are bit-identical to those stored.
std::vector<Eigen::MatrixXd> CachedMatrices(
    const std::string& key, const std::function<std::vector<Eigen::MatrixXd>()>& compute);

}  // namespace omokage::synthetic
