// PLACEHOLDER: replaced by the real speech parsing.
#include "speech/speech_line.h"

#include <yaml-cpp/yaml.h>

namespace omokage {
std::vector<SpeechLine> ParseSpeechLines(const YAML::Node&, const std::string& file) {
  throw InputError(FileLoc{file}, "speech is not supported yet");
}
}  // namespace omokage
