// Lip sync heard in a recording (speech/phoneme_recognition.h) against the truth:
// espeak-ng speaks known text in several voices and rates, its phoneme events give the
// true times, white noise at 20 dB SNR is added, and the take goes through the same
// SynthesizeSpeech a timeline's line does. Prints per take the correlation of the mouth
// opening with the clean voice's loudness (best lag within +-40 ms), the share of true
// bilabial stops (m, b, p) during which the mouth closes, and the decoding speed; then the
// correlation on Debian's real recordings (pocketsphinx-testdata), when installed.
//
//   build/tools/bench_lipsync/bench_lipsync [--language fr] [--snr DB] [--real-only]
//                                           [--dump DIR]
//
// --real-only skips the espeak-ng takes; --dump writes per real recording DIR/NAME.csv:
// every 10 ms the time, the envelope, the mouth opening and the event heard.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lag_correlation.h"
#include "speech/espeak_voice.h"
#include "speech/mouth_opening.h"
#include "speech/speech_track.h"
#include "speech/wav_file.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr double kPadSeconds = 0.4;  // silence before and after each take
constexpr int kLagFrames = 4;        // +-40 ms at 10 ms frames

const char* const kTexts[] = {
    "Maybe the big brown bear will pop up by the pond, my friend.",
    "Please bring me a map of the old mill by the river bank before noon.",
    "We met a man who sells pumpkins, apples and plums at the market in the morning.",
};

struct Voice {
  const char* name;
  int rate;
};
const Voice kVoices[] = {
    {"en-us", 175}, {"en", 140}, {"en+f3", 175}, {"en+m3", 220}, {"en-us+f2", 260}};

double Weight(const MouthShape& m, const char* viseme) {
  for (const auto& [name, w] : m.visemes) {
    if (name == viseme) return w;
  }
  return 0;
}

// The open-mouth visemes (tests/speech/speech_track_test.cpp's Opening).
double Opening(const MouthShape& m) {
  return Weight(m, "mouth_a") + Weight(m, "mouth_e") + Weight(m, "mouth_o");
}

// The best correlation of the opening (10 ms frames) with `envelope` within +-40 ms.
double BestCorrelation(const SpeechTrack& track, const std::vector<double>& envelope) {
  std::vector<double> opening;
  for (size_t i = 0; i < envelope.size(); ++i) {
    opening.push_back(Opening(MouthShapeAt(track, (double(i) + 0.5) * 0.01)));
  }
  double best = -1;
  for (int lag = -kLagFrames; lag <= kLagFrames; ++lag) {
    best = std::max(best, testing::LagCorrelation(envelope, opening, lag));
  }
  return best;
}

struct Closure {
  int stops = 0;
  int closed = 0;         // the opening falls to 0.2 or less during the stop or its closure
  int closed_strict = 0;  // ... from espeak-ng's event on (its release) alone
};

// Whether the mouth closes during each of the utterance's true m, b and p (their times
// offset by `offset`). espeak-ng's event of a stop comes at its release, after the silent
// closure when the lips are shut: the span starts kClosureSeconds earlier (and 20 ms more,
// the lead of the shapes over their sound).
constexpr double kClosureSeconds = 0.05;
Closure Bilabials(const SpeechTrack& track, const EspeakUtterance& spoken, double offset) {
  Closure c;
  for (size_t i = 0; i + 1 < spoken.phonemes.size(); ++i) {
    const std::string& name = spoken.phonemes[i].name;
    if (name != "m" && name != "b" && name != "p") continue;
    const double start = offset + spoken.phonemes[i].start - kClosureSeconds - 0.02;
    const double end = offset + spoken.phonemes[i + 1].start;
    ++c.stops;
    double least = 1, least_strict = 1;
    for (double t = start; t <= end; t += 0.002) {
      const double opening = Opening(MouthShapeAt(track, t));
      least = std::min(least, opening);
      if (t >= start + kClosureSeconds) least_strict = std::min(least_strict, opening);
    }
    c.closed += least <= 0.2;
    c.closed_strict += least_strict <= 0.2;
  }
  return c;
}

std::vector<float> Padded(const std::vector<float>& speech, int rate) {
  const auto pad = static_cast<size_t>(kPadSeconds * rate);
  std::vector<float> out(pad, 0.0f);
  out.insert(out.end(), speech.begin(), speech.end());
  out.resize(out.size() + pad, 0.0f);
  return out;
}

// `clean` with white noise `snr_db` below the RMS of its voiced 10 ms frames.
std::vector<float> WithNoise(const std::vector<float>& clean, int rate, double snr_db,
                             unsigned seed) {
  const std::vector<double> envelope = LoudnessEnvelope(clean, rate);
  const double threshold = SilenceThreshold(envelope);
  double sum = 0;
  int voiced = 0;
  for (double rms : envelope) {
    if (rms >= threshold) sum += rms * rms, ++voiced;
  }
  const double sigma = std::sqrt(sum / std::max(1, voiced)) * std::pow(10.0, -snr_db / 20);
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<float> out = clean;
  for (float& v : out) v = static_cast<float>(v + noise(random));
  return out;
}

struct Timed {
  SpeechTrack track;
  double seconds = 0;  // wall time of SynthesizeSpeech
};

Timed HeardTrack(const std::string& wav, const std::string& language) {
  SpeechLine line;
  line.audio_file = wav;
  line.language = language;
  const auto t0 = std::chrono::steady_clock::now();
  Timed timed{SynthesizeSpeech({line}), 0};
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return timed;
}

int Run(const std::string& language, double snr_db) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "omokage-bench-lipsync";
  std::filesystem::create_directories(dir);
  const int rate = EspeakSampleRate();
  std::printf("language %s, white noise at %g dB SNR\n", language.c_str(), snr_db);
  std::printf("%-8s %5s %7s %12s %10s %10s  %s\n", "voice", "wpm", "audio", "correlation",
              "bilabials", "s/minute", "timing");
  double sum_r = 0, audio_seconds = 0, decode_seconds = 0;
  Closure all;
  int takes = 0;
  std::vector<float> minute;  // every take, for one long take
  unsigned seed = 1;
  for (const Voice& voice : kVoices) {
    std::string text;
    for (const char* t : kTexts) text += std::string(t) + " ";
    const EspeakUtterance spoken = EspeakSpeak(text, voice.name, voice.rate, {});
    const std::vector<float> clean = Padded(spoken.samples, rate);
    const std::string wav = (dir / "take.wav").string();
    const std::vector<float> noisy = WithNoise(clean, rate, snr_db, seed++);
    WriteWavMono(wav, noisy, rate);
    minute.insert(minute.end(), noisy.begin(), noisy.end());
    const Timed heard = HeardTrack(wav, language);
    const double r = BestCorrelation(heard.track, LoudnessEnvelope(clean, rate));
    const Closure c = Bilabials(heard.track, spoken, kPadSeconds);
    const double seconds = double(clean.size()) / rate;
    std::printf("%-8s %5d %6.1fs %12.3f %5d/%-4d %10.2f  %s\n", voice.name, voice.rate, seconds, r,
                c.closed, c.stops, heard.seconds / seconds * 60,
                heard.track.notes.at(0).substr(2, 40).c_str());
    sum_r += r, all.stops += c.stops, all.closed += c.closed, ++takes;
    all.closed_strict += c.closed_strict;
    audio_seconds += seconds, decode_seconds += heard.seconds;
  }
  std::printf(
      "mean correlation %.3f; bilabials closed %d/%d (%.0f%%; from the release on alone "
      "%.0f%%); %.2f s per minute\n",
      sum_r / takes, all.closed, all.stops, 100.0 * all.closed / all.stops,
      100.0 * all.closed_strict / all.stops, decode_seconds / audio_seconds * 60);
  while (minute.size() < size_t(60 * rate))
    minute.insert(minute.end(), minute.begin(), minute.end());
  minute.resize(size_t(60 * rate));
  const std::string minute_wav = (dir / "minute.wav").string();
  WriteWavMono(minute_wav, minute, rate);
  std::printf("one take of 60 s (the takes above in a row): %.2f s\n",
              HeardTrack(minute_wav, language).seconds);
  return 0;
}

// Debian's real recordings (pocketsphinx-testdata): the LibriVox takes, the card names,
// and the raw 16 kHz takes (written to WAV in `dir` first); none when not installed.
std::vector<std::filesystem::path> RealRecordings(const std::filesystem::path& dir) {
  const std::filesystem::path data = "/usr/share/pocketsphinx/test/data";
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"librivox", "cards"}) {
    std::vector<std::filesystem::path> wavs;
    if (!std::filesystem::is_directory(data / folder)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(data / folder)) {
      if (entry.path().extension() == ".wav") wavs.push_back(entry.path());
    }
    std::sort(wavs.begin(), wavs.end());
    files.insert(files.end(), wavs.begin(), wavs.end());
  }
  for (const char* raw :
       {"goforward.raw", "numbers.raw", "something.raw", "tidigits/dhd.2934z.raw"}) {
    std::FILE* f = std::fopen((data / raw).c_str(), "rb");
    if (f == nullptr) continue;
    std::vector<float> samples;
    int16_t v = 0;
    while (std::fread(&v, sizeof v, 1, f) == 1) samples.push_back(float(v) / 32768.0f);
    std::fclose(f);
    const auto wav = dir / (std::filesystem::path(raw).stem().string() + ".wav");
    WriteWavMono(wav.string(), samples, 16000);
    files.push_back(wav);
  }
  return files;
}

// Per 10 ms: time, envelope, opening and the event heard there, for plotting.
void Dump(const std::filesystem::path& csv, const SpeechTrack& track,
          const std::vector<double>& envelope) {
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (f == nullptr) return;
  std::fprintf(f, "t,envelope,opening,phoneme\n");
  size_t k = 0;
  for (size_t i = 0; i < envelope.size(); ++i) {
    const double t = (double(i) + 0.5) * 0.01;
    while (k + 1 < track.phonemes.size() && track.phonemes[k].end <= t) ++k;
    const std::string name = k < track.phonemes.size() ? track.phonemes[k].phoneme : "";
    std::fprintf(f, "%.3f,%.6f,%.4f,%s\n", t, envelope[i], Opening(MouthShapeAt(track, t)),
                 name.c_str());
  }
  std::fclose(f);
}

// The transcripts of pocketsphinx-testdata's takes ("<s> words </s> (name)" lines), by
// the take's file name without extension.
std::map<std::string, std::string> Transcripts() {
  const std::filesystem::path data = "/usr/share/pocketsphinx/test/data";
  std::map<std::string, std::string> texts;
  for (const char* file : {"librivox/transcription", "cards/cards.transcription"}) {
    std::ifstream in(data / file);
    std::string line;
    while (std::getline(in, line)) {
      const size_t open = line.rfind('('), close = line.rfind(')');
      const size_t first = line.find("<s>"), last = line.find("</s>");
      if (open == std::string::npos || close < open || first == std::string::npos ||
          last == std::string::npos)
        continue;
      std::istringstream words(line.substr(first + 3, last - first - 3));
      std::string word, text;
      while (words >> word) text += (text.empty() ? "" : " ") + word;
      texts[line.substr(open + 1, close - open - 1)] = text;
    }
  }
  return texts;
}

// Each take with a transcript aligned to it (`voice` says the reference), and to the next
// take's transcript: accepted with its cost, excess and confidence, or refused and why.
void RunAligned(const std::vector<std::filesystem::path>& files, const std::string& voice,
                const std::string& dump) {
  const std::map<std::string, std::string> texts = Transcripts();
  std::vector<std::filesystem::path> with_text;
  for (const auto& file : files) {
    if (texts.count(file.stem().string()) != 0) with_text.push_back(file);
  }
  if (with_text.empty()) return;
  std::printf("aligned to their transcripts (voice %s), and to the next take's\n", voice.c_str());
  for (size_t i = 0; i < with_text.size(); ++i) {
    const std::filesystem::path& file = with_text[i];
    const std::filesystem::path& next = with_text[(i + 1) % with_text.size()];
    for (const auto& [label, text] : {std::pair{"own", texts.at(file.stem().string())},
                                      std::pair{"other", texts.at(next.stem().string())}}) {
      SpeechLine line;
      line.audio_file = file.string();
      line.text = text;
      line.voice = voice;
      std::printf("  %-48s %-5s ", file.filename().c_str(), label);
      try {
        const SpeechTrack track = SynthesizeSpeech({line});
        const LineAlignment& a = track.alignments.at(0);
        const std::vector<float> samples = track.sound.Dense();
        const double r = BestCorrelation(track, LoudnessEnvelope(samples, track.sound.sample_rate));
        if (!dump.empty() && std::string(label) == "own") {
          Dump(std::filesystem::path(dump) / (file.stem().string() + "-aligned-" + voice + ".csv"),
               track, LoudnessEnvelope(samples, track.sound.sample_rate));
        }
        std::printf("accepted: cost %.2f, excess %.2f, confidence %.2f; correlation %.3f\n", a.cost,
                    a.excess, a.confidence, r);
      } catch (const InputError& e) {
        const std::string why = e.detail();
        const size_t excess = why.find("excess cost");
        std::printf("refused: %s\n", excess != std::string::npos
                                         ? why.substr(excess, 16).c_str()
                                         : why.substr(why.find(" has ") + 1, 60).c_str());
      }
    }
  }
}

int RunReal(const std::string& language, const std::string& dump) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "omokage-bench-lipsync";
  std::filesystem::create_directories(dir);
  const std::vector<std::filesystem::path> files = RealRecordings(dir);
  if (files.empty()) return 0;
  std::printf("real recordings (pocketsphinx-testdata)\n");
  double real_r = 0, least = 1;
  for (const auto& file : files) {
    const Timed heard = HeardTrack(file.string(), language);
    const std::vector<float> samples = heard.track.sound.Dense();
    const std::vector<double> envelope = LoudnessEnvelope(samples, heard.track.sound.sample_rate);
    const double r = BestCorrelation(heard.track, envelope);
    const double seconds = double(samples.size()) / heard.track.sound.sample_rate;
    std::printf("  %-48s %5.1fs correlation %.3f, %.2f s/minute\n", file.filename().c_str(),
                seconds, r, heard.seconds / seconds * 60);
    if (!dump.empty())
      Dump(std::filesystem::path(dump) / (file.stem().string() + ".csv"), heard.track, envelope);
    real_r += r, least = std::min(least, r);
  }
  std::printf("mean correlation on real recordings %.3f, least %.3f\n",
              real_r / double(files.size()), least);
  for (const char* voice : {"en", "en-us"}) RunAligned(files, voice, dump);
  return 0;
}

}  // namespace
}  // namespace omokage

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::string language = "en";
  std::string dump;
  double snr_db = 20;
  bool real_only = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--real-only") == 0) real_only = true;
    if (i + 1 >= argc) continue;
    if (std::strcmp(argv[i], "--language") == 0) language = argv[i + 1];
    if (std::strcmp(argv[i], "--snr") == 0) snr_db = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--dump") == 0) dump = argv[i + 1];
  }
  if (!real_only && omokage::Run(language, snr_db) != 0) return 1;
  return omokage::RunReal(language, dump);
}
