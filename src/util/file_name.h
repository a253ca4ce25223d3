// File names whose kind is their extension.
#pragma once

#include <string>

namespace omokage {

/// The extension of a file name in lower case (".png"), or the name itself when it is
/// only one (".png" as a whole name); "" when it has none.
std::string LowerExtension(const std::string& path);

}  // namespace omokage
