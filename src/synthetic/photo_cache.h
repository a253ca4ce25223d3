// A disk cache of the synthetic actor's photos, so that every process does not render
// them again (rendering the 22 default photos costs seconds; reading them, milliseconds).
//
// Photos live in <cache>/synthetic-<build id>/, where <cache> is $OMOKAGE_CACHE_DIR,
// else $XDG_CACHE_HOME/omokage, else ~/.cache/omokage. The folder is keyed by the
// program's ELF build id, so a rebuilt renderer never reads an older one's photos.
// OMOKAGE_CACHE_DIR=off turns the cache off. Every failure (no build id, no home, a
// read-only disk, a damaged file) just means a cache miss: the photo is rendered.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>

namespace omokage::synthetic {

/// The image cached under `key` (a file-name-safe string naming everything the image
/// depends on besides the program), or render() stored under it. Thread-safe; a cached
/// image is pixel-identical to what render() returned when it was stored.
cv::Mat CachedPhoto(const std::string& key, const std::function<cv::Mat()>& render);

}  // namespace omokage::synthetic
