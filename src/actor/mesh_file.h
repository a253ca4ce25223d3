// Triangle-mesh files: one "a b c" of 0-based point indices per line; blank lines and
// lines starting with '#' are ignored.
#pragma once

#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "util/error.h"

namespace omokage {

/// Parses the text of a mesh file; `file` names it in messages. Each triangle's location
/// (file:line:col) is appended to `locations` when it is not null, for later checks.
/// Throws InputError on a line that is not three whole numbers.
TriangleMesh ParseMesh(const std::string& text, const std::string& file,
                       std::vector<FileLoc>* locations = nullptr);

/// The text of a mesh file, one triangle per line.
std::string FormatMesh(const TriangleMesh& mesh);

}  // namespace omokage
