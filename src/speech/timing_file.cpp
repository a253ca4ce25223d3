#include "speech/timing_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/error.h"
#include "util/input_file.h"
#include "util/output_guard.h"

namespace omokage {
namespace {

// The column (1-based) where `token` starts in `line`, searching from `from`.
int ColumnOf(const std::string& line, const std::string& token, size_t from = 0) {
  const size_t at = line.find(token, from);
  return at == std::string::npos ? 1 : static_cast<int>(at) + 1;
}

// `line` without its comment: a '#' that starts a word starts one. A '#' inside a word is
// part of it, as in espeak-ng's mnemonics a#, I# and e#.
std::string WithoutComment(const std::string& line) {
  for (size_t at = line.find('#'); at != std::string::npos; at = line.find('#', at + 1)) {
    const bool starts_word = at == 0 || std::isspace(static_cast<unsigned char>(line[at - 1]));
    if (starts_word) return line.substr(0, at);
  }
  return line;
}

// The hand-made SECONDS SYMBOL format (timing_file.h).
std::vector<PhonemeEvent> ParseSymbolTiming(const std::string& text, const std::string& path,
                                            double wav_seconds) {
  std::istringstream in(text);
  std::vector<PhonemeEvent> events;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string content = WithoutComment(line);
    std::istringstream fields(content);
    std::string time_text, symbol, extra;
    if (!(fields >> time_text)) continue;  // blank or comment
    const FileLoc loc{path, number, ColumnOf(line, time_text)};
    char* end = nullptr;
    const double time = std::strtod(time_text.c_str(), &end);
    if (*end != 0 || !std::isfinite(time)) {
      throw InputError(loc, "'" + time_text +
                                "' is not a time; write \"SECONDS SYMBOL\", e.g. \"0.25 mouth_a\"");
    }
    if (!(fields >> symbol)) {
      throw InputError(loc,
                       "a time without a symbol; write \"SECONDS SYMBOL\", e.g. \"0.25 mouth_a\"");
    }
    if (fields >> extra) {
      throw InputError(
          FileLoc{path, number,
                  ColumnOf(line, extra, loc.column + time_text.size() + symbol.size())},
          "unexpected '" + extra + "'; write one \"SECONDS SYMBOL\" per line");
    }
    if (time < 0)
      throw InputError(
          loc, "negative time " + time_text + "; times start at 0 (the start of the recording)");
    if (!events.empty() && time <= events.back().start) {
      throw InputError(loc, "time " + time_text + " is not after the previous entry's (" +
                                std::to_string(events.back().start) +
                                "); keep the entries in time order");
    }
    if (time >= wav_seconds) {
      throw InputError(loc, "time " + time_text + " is at or after the end of the recording (" +
                                std::to_string(wav_seconds) +
                                " s); remove it or use a longer recording");
    }
    if (!events.empty()) events.back().end = time;
    events.push_back({time, wav_seconds, symbol});
  }
  if (events.empty()) {
    throw InputError(FileLoc{path},
                     "the timing file has no entries; write one \"SECONDS SYMBOL\" per line, e.g. "
                     "\"0.25 mouth_a\"");
  }
  return events;
}

}  // namespace

std::vector<PhonemeEvent> ReadTimingFile(const std::string& path, double wav_seconds,
                                         double moho_fps, TimingFormat* format) {
  std::string text;
  try {
    text =
        ReadInputFile(path, kMaxTextFileBytes, "check the timing: path (relative to the timeline)");
  } catch (const InputError& e) {
    throw InputError(std::string("the timing file ") + e.what());
  }
  const TimingFormat read = TimingFormatOf(path, text);
  if (format != nullptr) *format = read;
  switch (read) {
    case TimingFormat::kRhubarbTsv:
      return ParseRhubarbTsv(text, path, wav_seconds);
    case TimingFormat::kRhubarbJson:
      return ParseRhubarbJson(text, path, wav_seconds);
    case TimingFormat::kMohoSwitch:
      return ParseMohoSwitch(text, path, wav_seconds, moho_fps);
    case TimingFormat::kSymbols:
      break;
  }
  return ParseSymbolTiming(text, path, wav_seconds);
}

}  // namespace omokage
