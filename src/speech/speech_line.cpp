// The `speech:` list of a timeline. Rules beyond the contract:
//   - a line is either spoken text {time, text, voice, rate, pitch}, a recording
//     {time, audio: FILE, timing: FILE, timing_fps: FPS} (any audio file libav reads,
//     audio_file.h; see timing_file.h and cue_files.h for the timing formats; timing_fps
//     only for a Moho switch file), a recording with its transcript {time, audio: FILE,
//     text, voice, rate, pitch}, whose timing comes from aligning the text to it
//     (alignment.h), so it has no timing:, timing_fps: or language:, or a recording alone
//     {time, audio: FILE, language: TAG} whose timing is heard in it
//     (phoneme_recognition.h);
//   - lines may be listed in any order, but no two may start at the same time, and a
//     recording must end before the next line starts (one mouth says one thing at a
//     time; text lines are checked the same way once spoken, in SynthesizeSpeech);
//   - the recordings last at most kMaxRecordingSeconds together (their rates may differ:
//     the track resamples them, speech_track.h).
#include "speech/speech_line.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "speech/audio_file.h"
#include "speech/espeak_voice.h"
#include "speech/phoneme_recognition.h"
#include "speech/timing_file.h"
#include "util/did_you_mean.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

// Any finite time is read; the limits below say what is wrong with it.
constexpr double kAnyNumber = 1e300;

const std::vector<std::string> kKeys = {"time",  "text",   "voice",      "rate",    "pitch",
                                        "audio", "timing", "timing_fps", "language"};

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

void ReadVoice(const YAML::Node& entry, const YamlReader& yaml, SpeechLine& line) {
  if (entry["voice"]) {
    line.voice = yaml.String(entry["voice"], "voice");
    if (!IsVoiceName(line.voice)) {
      throw InputError(yaml.Loc(entry["voice"]),
                       "'" + line.voice +
                           "' is not a voice name; write LANGUAGE or "
                           "LANGUAGE+VARIANT with letters, digits, - and _ only (e.g. en, en-us, "
                           "en+f3)");
    }
    if (!EspeakHasVoice(line.voice)) {
      throw InputError(yaml.Loc(entry["voice"]),
                       "unknown voice '" + line.voice + "'" +
                           DidYouMeanHint(line.voice, EspeakVoiceNames()) +
                           " (an espeak-ng voice: en, en-us, en-gb, fr, de, es, it, ja, zh, ...)");
    }
  }
  if (entry["rate"]) line.rate = yaml.Integer(entry["rate"], "rate (words per minute)", 80, 450);
  if (entry["pitch"]) line.pitch = yaml.Integer(entry["pitch"], "pitch", 0, 100);
}

// A recording without timing: its phonemes are heard in it when the track is made
// (phoneme_recognition.h), so only the audio file is read now.
void ReadRecordingAlone(const YAML::Node& entry, const YamlReader& yaml, SpeechLine& line,
                        double* seconds) {
  if (entry["timing_fps"]) {
    throw InputError(yaml.Loc(entry["timing_fps"]),
                     "timing_fps counts the frames of a Moho timing file, and this line has no "
                     "timing:; remove timing_fps");
  }
  if (entry["language"]) {
    line.language = yaml.String(entry["language"], "language");
    if (!IsVoiceName(line.language) || line.language.find('+') != std::string::npos) {
      throw InputError(yaml.Loc(entry["language"]),
                       "'" + line.language +
                           "' is not a language tag; write letters, digits, - and _ only "
                           "(e.g. en, en-us, fr, de)");
    }
  }
  line.audio_file = Resolved(yaml.String(entry["audio"], "audio"), yaml.file());
  AudioInfo info;
  try {
    info = ReadAudioInfo(line.audio_file);
  } catch (const InputError& e) {
    throw InputError(yaml.Loc(entry["audio"]), e.detail());
  }
  if (info.Duration() < kMinRecognisedSeconds) {
    std::ostringstream os;
    os << std::setprecision(2) << "the recording " << line.audio_file << " lasts "
       << info.Duration() << " s, too short to hear phonemes in (at least " << kMinRecognisedSeconds
       << " s); give a longer take, or timing: FILE";
    throw InputError(yaml.Loc(entry["audio"]), os.str());
  }
  *seconds = info.Duration();
}

// A recorded line: the audio and timing file must exist and be readable now. With a
// transcript (`aligned`), the audio file only: its timing comes from the text.
void ReadRecording(const YAML::Node& entry, const YamlReader& yaml, SpeechLine& line,
                   double* seconds, bool aligned) {
  for (const char* key : {"voice", "rate", "pitch"}) {
    if (entry[key] && !aligned) {
      throw InputError(yaml.Loc(entry[key]), std::string(key) +
                                                 " applies to text lines only; remove it from "
                                                 "this recorded (audio:) line");
    }
  }
  if (entry["language"] && aligned) {
    throw InputError(yaml.Loc(entry["language"]),
                     "language applies to a recording alone (its phonemes are heard in it); "
                     "this line's text is said by its voice:, so give voice: instead (e.g. "
                     "voice: fr)");
  }
  if (!entry["timing"] && !aligned) {
    ReadRecordingAlone(entry, yaml, line, seconds);
    return;
  }
  if (entry["language"]) {
    throw InputError(yaml.Loc(entry["language"]),
                     "language applies to a recording without timing (its phonemes are heard "
                     "in it); remove it, or remove timing: to have them heard");
  }
  line.audio_file = Resolved(yaml.String(entry["audio"], "audio"), yaml.file());
  if (!aligned) line.timing_file = Resolved(yaml.String(entry["timing"], "timing"), yaml.file());
  AudioInfo info;
  try {
    info = ReadAudioInfo(line.audio_file);
  } catch (const InputError& e) {
    throw InputError(yaml.Loc(entry["audio"]), e.detail());
  }
  if (info.frames == 0) {
    throw InputError(yaml.Loc(entry["audio"]),
                     "the recording " + line.audio_file + " holds no sound; record some speech");
  }
  *seconds = info.Duration();
  if (aligned) return;
  if (entry["timing_fps"]) {
    line.timing_fps = yaml.Number(entry["timing_fps"], "timing_fps (frames per second)", 1, 1000);
  }
  TimingFormat format = TimingFormat::kSymbols;
  try {
    ReadTimingFile(line.timing_file, info.Duration(), line.timing_fps, &format);
  } catch (const InputError& e) {
    if (!e.loc().file.empty()) throw;
    throw InputError(yaml.Loc(entry["timing"]), e.detail());
  }
  if (entry["timing_fps"] && format != TimingFormat::kMohoSwitch) {
    throw InputError(yaml.Loc(entry["timing_fps"]),
                     "timing_fps counts the frames of a Moho switch file (.dat), and " +
                         line.timing_file + " is not one; remove timing_fps");
  }
}

// A recording with its transcript is aligned: a timing file would say the same twice.
void CheckAlignedKeys(const YAML::Node& entry, const YamlReader& yaml) {
  if (entry["timing"]) {
    throw InputError(yaml.Loc(entry["timing"]),
                     "this line has text: and timing: for its recording; keep one: timing: "
                     "FILE says when each sound is said, text: has it found by aligning the "
                     "words to the recording");
  }
  if (entry["timing_fps"]) {
    throw InputError(yaml.Loc(entry["timing_fps"]),
                     "timing_fps counts the frames of a Moho switch file (timing:), and this "
                     "line aligns its text instead; remove timing_fps");
  }
}

SpeechLine ReadLine(const YAML::Node& entry, const YamlReader& yaml, double* seconds) {
  if (!entry.IsMap()) {
    throw InputError(
        yaml.Loc(entry),
        "a speech line must be a map like {time: 0.5, text: \"Hello\"}, got " + YamlShown(entry));
  }
  yaml.CheckMap(entry, "a speech line", kKeys);
  SpeechLine line;
  line.loc = yaml.Loc(entry);
  if (!entry["time"])
    throw InputError(line.loc, "a speech line needs time: SECONDS (when it starts)");
  line.time = yaml.Number(entry["time"], "time", -kAnyNumber, kAnyNumber);
  if (line.time < 0) {
    throw InputError(yaml.Loc(entry["time"]),
                     "negative time " + entry["time"].Scalar() + "; speech starts at 0 s or later");
  }
  if (line.time >= kMaxSpeechStart) {
    throw InputError(yaml.Loc(entry["time"]),
                     "time " + entry["time"].Scalar() +
                         " s is a day or more into the video; a line starts before 86400 s");
  }
  const bool text = static_cast<bool>(entry["text"]);
  const bool audio = static_cast<bool>(entry["audio"]);
  if (!text && !audio) {
    throw InputError(line.loc,
                     "a speech line needs text: \"WHAT IS SAID\" or audio: FILE (a "
                     "recording, with timing: FILE, with the text it says, or alone)");
  }
  if (text && audio) CheckAlignedKeys(entry, yaml);
  *seconds = 0;
  if (text) {
    line.text = yaml.String(entry["text"], "text");
    if (line.text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw InputError(yaml.Loc(entry["text"]),
                       "empty text; write what is said, or remove the line");
    }
    if (line.text.size() > kMaxLineTextBytes) {
      throw InputError(yaml.Loc(entry["text"]),
                       "this text has " + std::to_string(line.text.size()) + " bytes, more than " +
                           std::to_string(kMaxLineTextBytes) +
                           " (about 10 minutes of speech); split it into several lines");
    }
    for (const char* key : {"timing", "timing_fps", "language"}) {
      if (entry[key] && !audio) {
        throw InputError(yaml.Loc(entry[key]), std::string(key) +
                                                   " applies to recorded (audio:) lines only; "
                                                   "remove it from this text line");
      }
    }
    ReadVoice(entry, yaml, line);
  }
  if (audio) ReadRecording(entry, yaml, line, seconds, text);
  return line;
}

}  // namespace

std::vector<SpeechLine> ParseSpeechLines(const YAML::Node& speech, const std::string& file) {
  if (!speech.IsDefined() || speech.IsNull()) return {};
  const YamlReader yaml(file);
  if (!speech.IsSequence()) {
    throw InputError(yaml.Loc(speech),
                     "speech must be a list of lines like - {time: 0.5, text: \"Hello\"}, got " +
                         YamlShown(speech));
  }
  struct Parsed {
    SpeechLine line;
    double seconds;  // a recording's length, 0 for text
  };
  std::vector<Parsed> parsed;
  double recorded_seconds = 0;
  size_t text_bytes = 0;
  for (const auto& entry : speech) {
    double seconds = 0;
    parsed.push_back({ReadLine(entry, yaml, &seconds), seconds});
    text_bytes += parsed.back().line.text.size();
    if (text_bytes > kMaxSpeechTextBytes) {
      throw InputError(yaml.Loc(entry),
                       "with this line the speech has more than " +
                           std::to_string(kMaxSpeechTextBytes) +
                           " bytes of text (about 50 minutes of speech, which is held in "
                           "memory); make the video of several timelines");
    }
    recorded_seconds += seconds;
    if (recorded_seconds > kMaxRecordingSeconds) {
      throw InputError(yaml.Loc(entry["audio"]),
                       "with this one the recordings last more than " +
                           std::to_string(int(kMaxRecordingSeconds)) +
                           " s together (their sound is held in memory); make the video of "
                           "several timelines");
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
