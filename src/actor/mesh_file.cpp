#include "actor/mesh_file.h"

#include <charconv>
#include <sstream>

namespace omokage {
namespace {

// Columns (1-based) and texts of the whitespace-separated words of `line`.
std::vector<std::pair<int, std::string>> Words(const std::string& line) {
  std::vector<std::pair<int, std::string>> words;
  for (size_t i = 0; i < line.size();) {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    words.emplace_back(static_cast<int>(start) + 1, line.substr(start, i - start));
  }
  return words;
}

}  // namespace

TriangleMesh ParseMesh(const std::string& text, const std::string& file,
                       std::vector<FileLoc>* locations) {
  TriangleMesh mesh;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto words = Words(line);
    if (words.empty() || words[0].second[0] == '#') continue;
    if (words.size() != 3) {
      throw InputError(FileLoc{file, number, words[0].first},
                       "a triangle line has three point indices 'a b c', got " +
                           std::to_string(words.size()) + " fields");
    }
    Triangle triangle;
    for (int k = 0; k < 3; ++k) {
      const std::string& word = words[k].second;
      const char* end = word.data() + word.size();
      auto [ptr, ec] = std::from_chars(word.data(), end, triangle[k]);
      if (ec != std::errc() || ptr != end) {
        throw InputError(FileLoc{file, number, words[k].first},
                         "'" + word + "' is not a point index; write whole numbers from 0");
      }
    }
    mesh.push_back(triangle);
    if (locations) locations->push_back(FileLoc{file, number, words[0].first});
  }
  return mesh;
}

std::string FormatMesh(const TriangleMesh& mesh) {
  std::string text;
  for (const Triangle& t : mesh) {
    text += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  }
  return text;
}

}  // namespace omokage
