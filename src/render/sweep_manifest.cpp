#include "render/sweep_manifest.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "render/text_fields.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

std::string JsonNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", value == 0 ? 0.0 : value);
  return text;
}

// A YAML value as JSON: numbers stay numbers, true and false booleans, maps objects,
// lists arrays, and any other scalar a string.
std::string JsonValue(const YAML::Node& value) {
  if (value.IsMap()) {
    std::string out = "{";
    for (const auto& entry : value) {
      out += (out.size() > 1 ? ", " : "") + JsonString(entry.first.Scalar()) + ": " +
             JsonValue(entry.second);
    }
    return out + "}";
  }
  if (value.IsSequence()) {
    std::string out = "[";
    for (const auto& item : value) out += (out.size() > 1 ? ", " : "") + JsonValue(item);
    return out + "]";
  }
  if (const auto number = YamlNumber(value)) return JsonNumber(*number);
  const std::string text = value.IsScalar() ? value.Scalar() : "";
  if (text == "true" || text == "false") return text;
  return JsonString(text);
}

std::string RelativeTo(const std::string& path, const std::string& folder) {
  return std::filesystem::absolute(path)
      .lexically_normal()
      .lexically_relative(std::filesystem::absolute(folder).lexically_normal())
      .string();
}

std::string JsonHeader(const Sweep& sweep) {
  std::string names;
  for (const SweepVariable& v : sweep.variables) {
    names += (names.empty() ? "" : ", ") + JsonString(v.name);
  }
  std::ostringstream out;
  out << "{\"format\": " << JsonString(kSweepManifestFormat)
      << ", \"sweep\": " << JsonString(std::filesystem::path(sweep.file).filename().string())
      << ", \"count\": " << sweep.count << ", \"seed\": " << sweep.seed
      << ", \"grid\": " << (sweep.grid ? "true" : "false") << ", \"variables\": [" << names
      << "]}\n";
  return out.str();
}

}  // namespace

std::string FormatManifest(const Sweep& sweep, const std::vector<ManifestRow>& rows, bool csv,
                           const std::string& folder) {
  std::string out;
  if (csv) {
    out = "variation,video,data";
    for (const SweepVariable& v : sweep.variables) out += "," + v.name;
    out += "\n";
  } else {
    out = JsonHeader(sweep);
  }
  for (const ManifestRow& row : rows) {
    const std::string video = RelativeTo(row.video, folder), data = RelativeTo(row.data, folder);
    if (csv) {
      out += std::to_string(row.variation->index) + "," + CsvString(video) + "," + CsvString(data);
      for (const SweepValue& v : row.variation->values) out += "," + CsvString(ShownValue(v.value));
    } else {
      out += "{\"variation\": " + std::to_string(row.variation->index) +
             ", \"video\": " + JsonString(video) + ", \"data\": " + JsonString(data);
      for (const SweepValue& v : row.variation->values) {
        out += ", " + JsonString(v.variable) + ": " + JsonValue(v.value);
      }
      out += "}";
    }
    out += "\n";
  }
  return out;
}

}  // namespace omokage
