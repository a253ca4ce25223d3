#include "speech/cue_files.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <sstream>

#include "util/did_you_mean.h"
#include "util/error.h"
#include "util/file_name.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

// Any finite number is read; the rules below say what is wrong with it.
constexpr double kAnyNumber = 1e300;

// One cue as read, before the rules of the whole file are applied.
struct ReadCue {
  double start = 0;
  double end = NAN;     // NaN: until the next cue (or the end of the recording)
  std::string shape;    // as written, for messages
  std::string symbol;   // the event's symbol (CueShapeSymbol)
  bool closes = false;  // X or rest
  FileLoc loc;
};

std::string Number(double value) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
  return ec == std::errc() ? std::string(text, end) : std::to_string(value);
}

// The shape `name` of `set` as a cue at `loc`; InputError naming the set's shapes.
ReadCue ShapeCue(CueShapes set, const std::string& name, const FileLoc& loc,
                 const std::string& where) {
  const auto target = CueShapeTarget(set, name);
  if (!target) {
    throw InputError(loc, "unknown mouth shape '" + name + "'; " + where + " uses " +
                              JoinedList(CueShapeNames(set)) +
                              DidYouMeanHint(name, CueShapeNames(set)));
  }
  ReadCue cue;
  cue.shape = name;
  cue.symbol = CueShapeSymbol(set, name);
  cue.closes = target->viseme == "rest";
  cue.loc = loc;
  return cue;
}

void CheckStart(const ReadCue& cue, const ReadCue* previous, double previous_end) {
  if (cue.start < 0) {
    throw InputError(cue.loc, "negative time " + Number(cue.start) +
                                  "; times start at 0 (the start of the recording)");
  }
  if (previous != nullptr && cue.start <= previous->start) {
    throw InputError(cue.loc, "time " + Number(cue.start) + " is not after the previous cue's (" +
                                  Number(previous->start) + "); keep the cues in time order");
  }
  if (previous != nullptr && cue.start < previous_end) {
    throw InputError(cue.loc, "this cue starts at " + Number(cue.start) +
                                  " before the previous one ends (" + Number(previous_end) +
                                  "); cues may not overlap");
  }
}

// The events of `cues` for a recording of `wav_seconds`: the rules of cue_files.h.
std::vector<PhonemeEvent> EventsOf(const std::vector<ReadCue>& cues, const std::string& path,
                                   double wav_seconds, const std::string& example) {
  std::vector<PhonemeEvent> events;
  for (size_t i = 0; i < cues.size(); ++i) {
    const ReadCue& cue = cues[i];
    const ReadCue* previous = i > 0 ? &cues[i - 1] : nullptr;
    CheckStart(cue, previous, previous && !std::isnan(previous->end) ? previous->end : 0);
    if (!std::isnan(cue.end) && !(cue.end > cue.start)) {
      throw InputError(cue.loc, "this cue ends at " + Number(cue.end) + ", not after its start (" +
                                    Number(cue.start) + "); give it an end after its start");
    }
    if (cue.start >= wav_seconds) {
      if (cue.closes) continue;  // the tools close the mouth when the recording ends
      throw InputError(cue.loc,
                       "time " + Number(cue.start) + " is at or after the end of the recording (" +
                           Number(wav_seconds) + " s); remove it or use a longer recording");
    }
    if (!events.empty() && std::isnan(cues[i - 1].end)) events.back().end = cue.start;
    const double end = std::isnan(cue.end) ? wav_seconds : std::min(cue.end, wav_seconds);
    events.push_back({cue.start, end, cue.symbol});
  }
  if (events.empty()) {
    throw InputError(FileLoc{path},
                     "the timing file has no mouth cues before the end of the recording; "
                     "write at least one, e.g. " +
                         example);
  }
  return events;
}

// The lines of `text` (without '\r'), numbered from 1.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// The whitespace-separated words of `line` and the columns (1-based) where they start.
std::vector<std::pair<std::string, int>> Words(const std::string& line) {
  std::vector<std::pair<std::string, int>> words;
  size_t at = 0;
  while ((at = line.find_first_not_of(" \t", at)) != std::string::npos) {
    const size_t end = std::min(line.find_first_of(" \t", at), line.size());
    words.emplace_back(line.substr(at, end - at), static_cast<int>(at) + 1);
    at = end;
  }
  return words;
}

// Two words, `first_name` and SHAPE, else InputError saying to write `form`.
void CheckTwoWords(const std::vector<std::pair<std::string, int>>& words, const std::string& path,
                   int number, const std::string& form) {
  if (words.size() == 1) {
    throw InputError(FileLoc{path, number, words[0].second},
                     "a time without a mouth shape; write \"" + form + "\" per line");
  }
  if (words.size() > 2) {
    throw InputError(FileLoc{path, number, words[2].second},
                     "unexpected '" + words[2].first + "'; write one \"" + form + "\" per line");
  }
}

bool IsCommentOrBlank(const std::vector<std::pair<std::string, int>>& words) {
  return words.empty() || words[0].first[0] == '#';
}

// Whether every entry of a SECONDS SYMBOL file names one of Rhubarb's letters, and it
// has one at least: a hand-made file that merely starts with espeak-ng's E or D keeps
// its meaning.
bool AllRhubarbLetters(const std::string& text) {
  bool any = false;
  for (const std::string& line : Lines(text)) {
    const auto words = Words(line);
    if (IsCommentOrBlank(words)) continue;
    if (words.size() < 2 || !CueShapeTarget(CueShapes::kRhubarb, words[1].first)) return false;
    any = true;
  }
  return any;
}

bool StartsWith(const std::string& text, const std::string& head) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text.compare(first, head.size(), head) == 0;
}

constexpr const char* kTsvForm = "SECONDS<TAB>SHAPE";
constexpr const char* kTsvExample = "\"0.00\tX\"";

}  // namespace

TimingFormat TimingFormatOf(const std::string& path, const std::string& text) {
  const std::string ext = LowerExtension(path);
  if (ext == ".json") return TimingFormat::kRhubarbJson;
  if (ext == ".dat") return TimingFormat::kMohoSwitch;
  if (ext == ".tsv") return TimingFormat::kRhubarbTsv;
  if (StartsWith(text, "MohoSwitch1")) return TimingFormat::kMohoSwitch;
  if (StartsWith(text, "{")) return TimingFormat::kRhubarbJson;
  if (AllRhubarbLetters(text)) return TimingFormat::kRhubarbTsv;
  return TimingFormat::kSymbols;
}

std::vector<PhonemeEvent> ParseRhubarbTsv(const std::string& text, const std::string& path,
                                          double wav_seconds) {
  std::vector<ReadCue> cues;
  const std::vector<std::string> lines = Lines(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const int number = static_cast<int>(i) + 1;
    const auto words = Words(lines[i]);
    if (IsCommentOrBlank(words)) continue;
    const FileLoc loc{path, number, words[0].second};
    char* end = nullptr;
    const double time = std::strtod(words[0].first.c_str(), &end);
    if (*end != 0 || !std::isfinite(time)) {
      throw InputError(loc, "'" + words[0].first + "' is not a time; write \"" + kTsvForm +
                                "\", e.g. " + kTsvExample);
    }
    CheckTwoWords(words, path, number, kTsvForm);
    ReadCue cue = ShapeCue(CueShapes::kRhubarb, words[1].first,
                           FileLoc{path, number, words[1].second}, "Rhubarb's TSV");
    cue.start = time;
    cue.loc = loc;
    cues.push_back(cue);
  }
  return EventsOf(cues, path, wav_seconds, kTsvExample);
}

namespace {

// JSON is YAML 1.2 flow: the YAML reader parses it, and its errors are named as JSON's.
YAML::Node ParsedJson(const std::string& text, const std::string& path) {
  try {
    return ParseYaml(text, path);
  } catch (const InputError& e) {
    std::string detail = e.detail();
    if (const size_t at = detail.find("valid YAML"); at != std::string::npos) {
      detail.replace(at, 10, "valid JSON");
    }
    throw InputError(e.loc(), detail);
  }
}

}  // namespace

std::vector<PhonemeEvent> ParseRhubarbJson(const std::string& text, const std::string& path,
                                           double wav_seconds) {
  const YamlReader yaml(path);
  const YAML::Node root = ParsedJson(text, path);
  if (!root.IsMap()) {
    throw InputError(FileLoc{path, 1, 1},
                     "a Rhubarb JSON file is an object {\"mouthCues\": [...]}, got " +
                         YamlShown(root) + "; export it with rhubarb -f json");
  }
  const auto keys = yaml.Keys(root, "a Rhubarb JSON file", {"metadata", "mouthCues"});
  const YAML::Node list = yaml.Required(root, keys, "mouthCues",
                                        "\"mouthCues\": [{\"start\": 0, \"end\": 0.2, "
                                        "\"value\": \"X\"}]");
  if (!list.IsSequence()) {
    yaml.Fail(list, "mouthCues must be a list of {\"start\", \"end\", \"value\"} cues, got " +
                        YamlShown(list));
  }
  std::vector<ReadCue> cues;
  for (const YAML::Node& entry : list) {
    const auto cue_keys = yaml.Keys(entry, "a mouth cue", {"start", "end", "value"});
    const std::string example = "{\"start\": 0.1, \"end\": 0.3, \"value\": \"D\"}";
    const YAML::Node value = yaml.Required(entry, cue_keys, "value", example);
    ReadCue cue = ShapeCue(CueShapes::kRhubarb, yaml.String(value, "value"), yaml.Loc(value),
                           "Rhubarb's JSON");
    cue.start = yaml.Number(yaml.Required(entry, cue_keys, "start", example), "start", -kAnyNumber,
                            kAnyNumber);
    cue.end =
        yaml.Number(yaml.Required(entry, cue_keys, "end", example), "end", -kAnyNumber, kAnyNumber);
    cue.loc = yaml.Loc(entry);
    cues.push_back(cue);
  }
  return EventsOf(cues, path, wav_seconds, "{\"start\": 0, \"end\": 0.2, \"value\": \"X\"}");
}

namespace {

constexpr const char* kMohoHeader = "MohoSwitch1";
constexpr const char* kMohoForm = "FRAME SHAPE";

// Which shape names a Moho file uses: Preston Blair's unless one of its names is a
// Rhubarb letter that Preston Blair has not (Rhubarb's --exportFormat dat writes letters;
// "E" is in both sets and alone means Preston Blair's).
CueShapes MohoShapeSet(const std::vector<std::string>& lines) {
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto words = Words(lines[i]);
    if (words.size() < 2) continue;
    const std::string& name = words[1].first;
    if (!CueShapeTarget(CueShapes::kPrestonBlair, name) &&
        CueShapeTarget(CueShapes::kRhubarb, name))
      return CueShapes::kRhubarb;
  }
  return CueShapes::kPrestonBlair;
}

void CheckMohoHeader(const std::vector<std::string>& lines, const std::string& path) {
  std::string first = lines.empty() ? "" : lines[0];
  if (first.rfind("\xEF\xBB\xBF", 0) == 0) first = first.substr(3);  // a byte-order mark
  while (!first.empty() && (first.back() == ' ' || first.back() == '\t')) first.pop_back();
  if (first != kMohoHeader) {
    throw InputError(FileLoc{path, 1, 1},
                     "a Moho switch file starts with the line " + std::string(kMohoHeader) +
                         "; add it (export from Papagayo or Moho, or rhubarb -f dat)");
  }
}

// The frame number `word` at `loc`: a whole number from 1.
long long MohoFrame(const std::string& word, const FileLoc& loc) {
  char* end = nullptr;
  errno = 0;
  const long long frame = std::strtoll(word.c_str(), &end, 10);
  if (*end != 0 || word.empty() || errno != 0) {
    throw InputError(
        loc, "'" + word + "' is not a frame number; write \"" + kMohoForm + "\", e.g. \"1 rest\"");
  }
  if (frame < 1) {
    throw InputError(loc, "frame " + word +
                              " is before the first; Moho counts frames from 1 "
                              "(the start of the recording)");
  }
  return frame;
}

}  // namespace

std::vector<PhonemeEvent> ParseMohoSwitch(const std::string& text, const std::string& path,
                                          double wav_seconds, double fps) {
  const std::vector<std::string> lines = Lines(text);
  CheckMohoHeader(lines, path);
  const CueShapes set = MohoShapeSet(lines);
  std::vector<ReadCue> cues;
  long long previous_frame = 0;
  for (size_t i = 1; i < lines.size(); ++i) {
    const int number = static_cast<int>(i) + 1;
    const auto words = Words(lines[i]);
    if (IsCommentOrBlank(words)) continue;
    const FileLoc loc{path, number, words[0].second};
    const long long frame = MohoFrame(words[0].first, loc);
    CheckTwoWords(words, path, number, kMohoForm);
    if (frame <= previous_frame) {
      throw InputError(loc, "frame " + words[0].first + " is not after the previous line's (" +
                                std::to_string(previous_frame) +
                                "); keep the lines in frame order");
    }
    previous_frame = frame;
    ReadCue cue = ShapeCue(set, words[1].first, FileLoc{path, number, words[1].second},
                           set == CueShapes::kRhubarb ? "a Moho file of Rhubarb letters"
                                                      : "a Moho file of Preston Blair names");
    cue.start = double(frame - 1) / fps;
    cue.loc = loc;
    cues.push_back(cue);
  }
  return EventsOf(cues, path, wav_seconds, "\"1 rest\" after the MohoSwitch1 line");
}

std::vector<MouthCue> MouthCuesOf(const std::vector<PhonemeEvent>& events, double end_time) {
  std::vector<MouthCue> cues;
  double covered = 0;  // cues tile [0, covered)
  for (const PhonemeEvent& e : events) {
    if (e.start > covered) cues.push_back({covered, e.start, {"rest", 0}});
    VisemeTarget target = VisemeOf(e.phoneme);
    target.strength *= e.gain;  // a quiet vowel of a recording is its smaller shape
    cues.push_back({e.start, e.end, target});
    covered = e.end;
  }
  if (end_time > covered) cues.push_back({covered, end_time, {"rest", 0}});
  return cues;
}

bool IsCueFileName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".tsv" || ext == ".json" || ext == ".dat";
}

namespace {

double EndOf(const std::vector<MouthCue>& cues) { return cues.empty() ? 0 : cues.back().end; }

// Rhubarb's TSV: each cue's start and shape, then X at the end.
std::string FormatTsv(const std::vector<MouthCue>& cues) {
  std::string out;
  for (const MouthCue& cue : cues) {
    out += Number(cue.start) + "\t" + CueShapeOf(CueShapes::kRhubarb, cue.target) + "\n";
  }
  return out + Number(EndOf(cues)) + "\tX\n";
}

// Rhubarb's JSON, laid out as Rhubarb lays it out.
std::string FormatJson(const std::vector<MouthCue>& cues) {
  std::string out = "{\n  \"metadata\": {\n    \"duration\": " + Number(EndOf(cues)) +
                    "\n  },\n  \"mouthCues\": [\n";
  for (size_t i = 0; i < cues.size(); ++i) {
    out += "    { \"start\": " + Number(cues[i].start) + ", \"end\": " + Number(cues[i].end) +
           ", \"value\": \"" + CueShapeOf(CueShapes::kRhubarb, cues[i].target) + "\" }" +
           (i + 1 < cues.size() ? ",\n" : "\n");
  }
  return out + "  ]\n}\n";
}

// Moho's switch file in Preston Blair's names: frame 1 is 0 s.
std::string FormatMoho(const std::vector<MouthCue>& cues, double fps) {
  std::vector<std::pair<long long, std::string>> frames;
  for (const MouthCue& cue : cues) {
    const long long frame = 1 + std::llround(cue.start * fps);
    const std::string shape = CueShapeOf(CueShapes::kPrestonBlair, cue.target);
    if (!frames.empty() && frames.back().first == frame) {
      frames.back().second = shape;  // the later cue holds from this frame on
    } else {
      frames.emplace_back(frame, shape);
    }
  }
  // The closing rest at or after the end, so that the last shape holds to the end.
  long long last = 1 + static_cast<long long>(std::ceil(EndOf(cues) * fps));
  while (double(last - 1) / fps < EndOf(cues)) ++last;  // (last - 1) * fps rounded down
  if (!frames.empty() && last <= frames.back().first) last = frames.back().first + 1;
  frames.emplace_back(last, "rest");
  std::string out = std::string(kMohoHeader) + "\n";
  for (const auto& [frame, shape] : frames) out += std::to_string(frame) + " " + shape + "\n";
  return out;
}

}  // namespace

std::string FormatMouthCues(const std::vector<MouthCue>& cues, const std::string& path,
                            double fps) {
  const std::string ext = LowerExtension(path);
  if (ext == ".json") return FormatJson(cues);
  if (ext == ".dat") return FormatMoho(cues, fps);
  return FormatTsv(cues);
}

}  // namespace omokage
