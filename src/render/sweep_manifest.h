// A sweep's manifest (docs/sweeps.md): one row per variation, naming its video and data
// file and the value each variable got, as JSON Lines or CSV by the file's name.
#pragma once

#include <string>
#include <vector>

#include "timeline/sweep.h"

namespace omokage {

/// The version written in a manifest's header row.
inline constexpr const char* kSweepManifestFormat = "omokage-sweep-manifest/1";

/// The files of one variation, as the manifest names them.
struct ManifestRow {
  const Variation* variation = nullptr;
  std::string video, data;
};

/// The manifest's text: JSON Lines (a header row, then a row per variation) when
/// `csv` is false, else CSV with a header line. File names are written relative to
/// `folder` (the manifest's), so the set of files can be moved as one.
std::string FormatManifest(const Sweep& sweep, const std::vector<ManifestRow>& rows, bool csv,
                           const std::string& folder);

}  // namespace omokage
