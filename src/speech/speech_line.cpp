// The `speech:` list of a timeline. Rules beyond the contract:
//   - a line is either spoken text {time, text, voice, rate, pitch} or a recording
//     {time, audio: FILE.wav, timing: FILE} (see timing_file.h for its format);
//   - lines may be listed in any order, but no two may start at the same time, and a
//     recording must end before the next line starts (one mouth says one thing at a
//     time; text lines are checked the same way once spoken, in SynthesizeSpeech);
//   - every recording has the same sample rate.
#include "speech/speech_line.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "speech/espeak_voice.h"
#include "speech/timing_file.h"
#include "speech/wav_file.h"
#include "util/yaml_node.h"
#include "util/did_you_mean.h"

namespace omokage {
namespace {

const std::vector<std::string> kKeys = {"time",  "text",  "voice", "rate",
                                        "pitch", "audio", "timing"};

void CheckKeys(const YAML::Node& entry, const std::string& file) {
  for (const auto& kv : entry) {
    const std::string key = kv.first.Scalar();
    if (std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end()) continue;
    const std::string guess = DidYouMean(key, kKeys);
    throw InputError(YamlLoc(kv.first, file),
                     "unknown key '" + key + "' in a speech line" +
                         (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                         " (known keys: time, text, voice, rate, pitch, audio, timing)");
  }
}

double Number(const YAML::Node& node, const std::string& key, const std::string& file) {
  const std::optional<double> value = YamlNumber(node);
  if (!value) {
    throw InputError(YamlLoc(node, file), key + " must be a number, got " + YamlShown(node));
  }
  return *value;
}

int Integer(const YAML::Node& node, const std::string& key, int lo, int hi,
            const std::string& file) {
  const double value = Number(node, key, file);
  if (value != std::floor(value) || value < lo || value > hi) {
    throw InputError(YamlLoc(node, file), key + " is " + YamlShown(node) +
                                              "; it must be a whole number from " +
                                              std::to_string(lo) + " to " + std::to_string(hi));
  }
  return static_cast<int>(value);
}

std::string Text(const YAML::Node& node, const std::string& key, const std::string& file) {
  if (!node.IsScalar()) {
    throw InputError(YamlLoc(node, file), key + " must be a text value, got " + YamlShown(node));
  }
  return node.Scalar();
}

std::string Resolved(const std::string& path, const std::string& timeline_file) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(timeline_file).parent_path() / p).lexically_normal().string();
}

// espeak-ng takes a voice name as a path below its data folder: only names of the form
// LANGUAGE[+VARIANT] (letters, digits, '-', '_') may reach it, never '/' or "..".
bool IsVoiceName(const std::string& voice) {
  const auto is_word = [](const std::string& w) {
    return !w.empty() && w.size() <= 40 &&
           w.find_first_not_of(
               "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") ==
               std::string::npos;
  };
  const size_t plus = voice.find('+');
  if (plus == std::string::npos) return is_word(voice);
  return is_word(voice.substr(0, plus)) && is_word(voice.substr(plus + 1));
}

void ReadVoice(const YAML::Node& entry, const std::string& file, SpeechLine& line) {
  if (entry["voice"]) {
    line.voice = Text(entry["voice"], "voice", file);
    if (!IsVoiceName(line.voice)) {
      throw InputError(YamlLoc(entry["voice"], file),
                       "'" + line.voice +
                           "' is not a voice name; write LANGUAGE or "
                           "LANGUAGE+VARIANT with letters, digits, - and _ only (e.g. en, en-us, "
                           "en+f3)");
    }
    if (!EspeakHasVoice(line.voice)) {
      const std::string guess = DidYouMean(line.voice, EspeakVoiceNames());
      throw InputError(YamlLoc(entry["voice"], file),
                       "unknown voice '" + line.voice + "'" +
                           (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                           " (an espeak-ng voice: en, en-us, en-gb, fr, de, es, it, ja, zh, ...)");
    }
  }
  if (entry["rate"]) line.rate = Integer(entry["rate"], "rate (words per minute)", 80, 450, file);
  if (entry["pitch"]) line.pitch = Integer(entry["pitch"], "pitch", 0, 100, file);
}

// A recorded line: the WAV and timing file must exist and be readable now.
void ReadRecording(const YAML::Node& entry, const std::string& file, SpeechLine& line,
                   double* seconds, int* rate) {
  for (const char* key : {"voice", "rate", "pitch"}) {
    if (entry[key]) {
      throw InputError(YamlLoc(entry[key], file), std::string(key) +
                                                      " applies to text lines only; remove it from "
                                                      "this recorded (audio:) line");
    }
  }
  if (!entry["timing"]) {
    throw InputError(YamlLoc(entry, file),
                     "a recorded line needs timing: FILE too (when each "
                     "phoneme or viseme is said; see the README)");
  }
  line.audio_file = Resolved(Text(entry["audio"], "audio", file), file);
  line.timing_file = Resolved(Text(entry["timing"], "timing", file), file);
  WavInfo info;
  try {
    info = ReadWavInfo(line.audio_file);
  } catch (const InputError& e) {
    throw InputError(YamlLoc(entry["audio"], file), e.detail());
  }
  if (info.frames == 0) {
    throw InputError(YamlLoc(entry["audio"], file),
                     "the WAV file " + line.audio_file + " is empty; record some speech");
  }
  try {
    ReadTimingFile(line.timing_file, info.Duration());
  } catch (const InputError& e) {
    if (!e.loc().file.empty()) throw;
    throw InputError(YamlLoc(entry["timing"], file), e.detail());
  }
  *seconds = info.Duration();
  *rate = info.sample_rate;
}

SpeechLine ReadLine(const YAML::Node& entry, const std::string& file, double* seconds, int* rate) {
  if (!entry.IsMap()) {
    throw InputError(
        YamlLoc(entry, file),
        "a speech line must be a map like {time: 0.5, text: \"Hello\"}, got " + YamlShown(entry));
  }
  CheckKeys(entry, file);
  SpeechLine line;
  line.loc = YamlLoc(entry, file);
  if (!entry["time"])
    throw InputError(line.loc, "a speech line needs time: SECONDS (when it starts)");
  line.time = Number(entry["time"], "time", file);
  if (line.time < 0) {
    throw InputError(YamlLoc(entry["time"], file),
                     "negative time " + entry["time"].Scalar() + "; speech starts at 0 s or later");
  }
  if (line.time >= kMaxSpeechStart) {
    throw InputError(YamlLoc(entry["time"], file),
                     "time " + entry["time"].Scalar() +
                         " s is a day or more into the video; a line starts before 86400 s");
  }
  const bool text = static_cast<bool>(entry["text"]);
  const bool audio = static_cast<bool>(entry["audio"]);
  if (text == audio) {
    throw InputError(
        line.loc,
        text ? "a speech line has both text: and audio:; keep one (spoken text, or a recording "
               "with its timing file)"
             : "a speech line needs text: \"WHAT IS SAID\" (or audio: FILE.wav with timing: FILE)");
  }
  *seconds = 0;
  *rate = 0;
  if (text) {
    line.text = Text(entry["text"], "text", file);
    if (line.text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw InputError(YamlLoc(entry["text"], file),
                       "empty text; write what is said, or remove the line");
    }
    if (line.text.size() > kMaxLineTextBytes) {
      throw InputError(YamlLoc(entry["text"], file),
                       "this text has " + std::to_string(line.text.size()) + " bytes, more than " +
                           std::to_string(kMaxLineTextBytes) +
                           " (about 10 minutes of speech); split it into several lines");
    }
    ReadVoice(entry, file, line);
  } else {
    ReadRecording(entry, file, line, seconds, rate);
  }
  return line;
}

}  // namespace

std::vector<SpeechLine> ParseSpeechLines(const YAML::Node& speech, const std::string& file) {
  if (!speech.IsDefined() || speech.IsNull()) return {};
  if (!speech.IsSequence()) {
    throw InputError(YamlLoc(speech, file),
                     "speech must be a list of lines like - {time: 0.5, text: \"Hello\"}, got " +
                         YamlShown(speech));
  }
  struct Parsed {
    SpeechLine line;
    double seconds;  // a recording's length, 0 for text
  };
  std::vector<Parsed> parsed;
  int recording_rate = 0;
  size_t text_bytes = 0;
  for (const auto& entry : speech) {
    double seconds = 0;
    int rate = 0;
    parsed.push_back({ReadLine(entry, file, &seconds, &rate), seconds});
    text_bytes += parsed.back().line.text.size();
    if (text_bytes > kMaxSpeechTextBytes) {
      throw InputError(YamlLoc(entry, file),
                       "with this line the speech has more than " +
                           std::to_string(kMaxSpeechTextBytes) +
                           " bytes of text (about 50 minutes of speech, which is held in "
                           "memory); make the video of several timelines");
    }
    if (rate == 0) continue;
    if (recording_rate == 0) {
      recording_rate = rate;
    } else if (rate != recording_rate) {
      throw InputError(YamlLoc(entry["audio"], file),
                       "the WAV file " + parsed.back().line.audio_file + " is at " +
                           std::to_string(rate) + " Hz but an earlier recording is at " +
                           std::to_string(recording_rate) +
                           " Hz; convert it, e.g. ffmpeg -i IN -ar " +
                           std::to_string(recording_rate) + " OUT.wav");
    }
  }
  std::stable_sort(parsed.begin(), parsed.end(),
                   [](const Parsed& a, const Parsed& b) { return a.line.time < b.line.time; });
  for (size_t i = 1; i < parsed.size(); ++i) {
    const Parsed& prev = parsed[i - 1];
    const SpeechLine& line = parsed[i].line;
    if (line.time == prev.line.time || line.time < prev.line.time + prev.seconds) {
      std::ostringstream os;
      os << "this line starts at " << line.time << " s while the line at "
         << prev.line.loc.ToString() << " (" << prev.line.time << " s) is still speaking";
      if (prev.seconds > 0) os << " until " << prev.line.time + prev.seconds << " s";
      os << "; start it later (lines may not overlap)";
      throw InputError(line.loc, os.str());
    }
  }
  std::vector<SpeechLine> lines;
  for (auto& p : parsed) lines.push_back(std::move(p.line));
  return lines;
}

}  // namespace omokage
