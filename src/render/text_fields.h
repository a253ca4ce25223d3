// Text as the fields of the files render writes beside its videos take it: JSON strings
// and CSV fields (the per-frame data, a sweep's manifest).
#pragma once

#include <string>

namespace omokage {

/// `text` as a JSON string, quoted and escaped.
std::string JsonString(const std::string& text);
/// `text` as a quoted CSV field (RFC 4180: a quote doubled).
std::string CsvString(const std::string& text);

}  // namespace omokage
