// PocketSphinx in allphone mode: the phone language model of the en-us model scores
// sequences of phones, with no words or dictionary, so any English speech is heard as
// phones with their 10 ms frames (docs/method.md, "Lip sync from a recording").
//
// Long recordings are decoded in pieces of about 30 s, cut at the quietest frame near
// each 30 s mark, so the decoder's memory stays that of 30 s whatever the length.
#include "speech/phoneme_recognition.h"

#include <pocketsphinx.h>
#include <sphinxbase/err.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <unordered_map>

#include "speech/mouth_opening.h"
#include "speech/visemes.h"

namespace omokage {
namespace {

constexpr const char* kDebianModelDir = "/usr/share/pocketsphinx/model/en-us";
constexpr double kFrameSeconds = 0.01;  // PocketSphinx's default -frate 100
constexpr double kPieceSeconds = 30;
constexpr double kPieceSlackSeconds = 5;  // a cut moves this far to find a quiet frame

std::string AcousticModelDir() { return PocketSphinxModelDir() + "/en-us"; }
std::string PhoneModelFile() { return PocketSphinxModelDir() + "/en-us-phone.lm.bin"; }

// The en-us phone set (CMU/ARPAbet, the model's mdef) and the espeak-ng mnemonics of
// the same sounds (ph_english): docs/mouth-cues.md, "Recognised phones".
const std::unordered_map<std::string, std::string>& ArpabetTable() {
  static const auto* table = new std::unordered_map<std::string, std::string>{
      {"AA", "A:"}, {"AE", "a"}, {"AH", "V"}, {"AO", "O:"}, {"AW", "aU"}, {"AY", "aI"}, {"B", "b"},
      {"CH", "tS"}, {"D", "d"},  {"DH", "D"}, {"EH", "E"},  {"ER", "3:"}, {"EY", "eI"}, {"F", "f"},
      {"G", "g"},   {"HH", "h"}, {"IH", "I"}, {"IY", "i:"}, {"JH", "dZ"}, {"K", "k"},   {"L", "l"},
      {"M", "m"},   {"N", "n"},  {"NG", "N"}, {"OW", "oU"}, {"OY", "OI"}, {"P", "p"},   {"R", "r"},
      {"S", "s"},   {"SH", "S"}, {"T", "t"},  {"TH", "T"},  {"UH", "U"},  {"UW", "u:"}, {"V", "v"},
      {"W", "w"},   {"Y", "j"},  {"Z", "z"},  {"ZH", "Z"},
  };
  return *table;
}

struct ConfigDeleter {
  void operator()(cmd_ln_t* config) const { cmd_ln_free_r(config); }
};
struct DecoderDeleter {
  void operator()(ps_decoder_t* decoder) const { ps_free(decoder); }
};
using Decoder = std::unique_ptr<ps_decoder_t, DecoderDeleter>;

// Settings of CMU's phoneme recognition guide: wide beams, and the phone model weighed
// as a word model would be. Context-independent phones (-allphone_ci) decode about 150
// times faster than triphones here (docs/performance.md, "Lip sync from a recording") and
// place much the same phones. PocketSphinx's own silence removal is off: it drops frames,
// which shifts the times of every phone after them. The log goes nowhere: a run prints
// one line per problem.
Decoder MakeDecoder() {
  err_set_logfp(nullptr);
  const std::string hmm = AcousticModelDir();
  const std::string lm = PhoneModelFile();
  std::unique_ptr<cmd_ln_t, ConfigDeleter> config(
      cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-allphone", lm.c_str(),
                  "-allphone_ci", "yes", "-remove_silence", "no", "-backtrace", "no", "-beam",
                  "1e-20", "-pbeam", "1e-20", "-lw", "2.0", "-logfn", "/dev/null", nullptr));
  if (!config) throw std::runtime_error("PocketSphinx refused its settings");
  Decoder decoder(ps_init(config.get()));  // holds its own reference to the config
  if (!decoder) {
    throw std::runtime_error("PocketSphinx could not load its model from " +
                             PocketSphinxModelDir() +
                             "; reinstall pocketsphinx-en-us (tools/install-deps.sh)");
  }
  return decoder;
}

// 16-bit samples for the decoder, with a dither of +-2 LSB (a fixed sequence, so the same
// recording is always heard alike): digital silence (exact zeros) has no log energy, and
// the decoder's cepstral mean, learnt from it, would hear the speech after it as silence.
std::vector<int16_t> Pcm16(const std::vector<float>& samples, size_t first, size_t end) {
  std::vector<int16_t> pcm(end - first);
  uint32_t noise = 12345;
  for (size_t i = first; i < end; ++i) {
    noise = noise * 1664525u + 1013904223u;  // Numerical Recipes' LCG
    const int dither = static_cast<int>(noise >> 30) - 2 + static_cast<int>((noise >> 29) & 1);
    const float v = std::clamp(samples[i], -1.0f, 1.0f);
    const long value = std::lround(v * 32767.0f) + dither;
    pcm[i - first] = static_cast<int16_t>(std::clamp(value, -32768L, 32767L));
  }
  return pcm;
}

// The phones of samples [first, end) in seconds from sample 0.
void DecodePiece(ps_decoder_t* decoder, const std::vector<float>& samples, size_t first, size_t end,
                 std::vector<PhonemeEvent>* events) {
  const std::vector<int16_t> pcm = Pcm16(samples, first, end);
  if (ps_start_utt(decoder) < 0) throw std::runtime_error("PocketSphinx could not start");
  ps_process_raw(decoder, pcm.data(), pcm.size(), FALSE, TRUE);
  ps_end_utt(decoder);
  const double offset = double(first) / kRecognitionRate;
  const double piece_end = double(end) / kRecognitionRate;
  for (ps_seg_t* seg = ps_seg_iter(decoder); seg != nullptr; seg = ps_seg_next(seg)) {
    int first_frame = 0, last_frame = 0;
    ps_seg_frames(seg, &first_frame, &last_frame);
    const double start = offset + first_frame * kFrameSeconds;
    const double stop = std::min(piece_end, offset + (last_frame + 1) * kFrameSeconds);
    if (stop > start) events->push_back({start, stop, EspeakOfArpabet(ps_seg_word(seg))});
  }
}

// Where to cut near `target`: the quietest 10 ms frame within the slack.
size_t QuietCut(const std::vector<float>& samples, size_t target) {
  const auto frame = static_cast<size_t>(kRecognitionRate * kFrameSeconds);
  const auto slack = static_cast<size_t>(kRecognitionRate * kPieceSlackSeconds);
  size_t best = target;
  double best_energy = INFINITY;
  for (size_t at = target - slack; at + frame <= target + slack && at + frame <= samples.size();
       at += frame) {
    double energy = 0;
    for (size_t i = at; i < at + frame; ++i) energy += double(samples[i]) * samples[i];
    if (energy < best_energy) {
      best_energy = energy;
      best = at + frame / 2;
    }
  }
  return best;
}

// Events joined so they tile [0, seconds): gaps are rest, neighbours of one name merge.
std::vector<PhonemeEvent> Tiled(const std::vector<PhonemeEvent>& events, double seconds) {
  std::vector<PhonemeEvent> tiled;
  const auto add = [&](double start, double end, const std::string& name) {
    if (!(end > start)) return;
    if (!tiled.empty() && tiled.back().phoneme == name) {
      tiled.back().end = end;
    } else {
      tiled.push_back({start, end, name});
    }
  };
  double at = 0;
  for (const PhonemeEvent& e : events) {
    const double start = std::max(at, e.start);
    add(at, start, "_");
    add(start, std::min(e.end, seconds), e.phoneme);
    at = std::max(at, std::min(e.end, seconds));
  }
  add(at, seconds, "_");
  return tiled;
}

// Silence the decoder filled with phones (noise heard as breath or consonants, a stop's
// closure merged into its vowel) becomes rest: where the voice is quieter than the silence
// threshold for kSilenceGateSeconds, the mouth is shut whatever was heard.
constexpr double kSilenceGateSeconds = 0.03;

}  // namespace

std::vector<PhonemeEvent> GatedBySilence(const std::vector<PhonemeEvent>& events,
                                         const std::vector<float>& samples, int rate,
                                         bool keep_closures) {
  const std::vector<Span> silent = SilentSpans(samples, rate, kSilenceGateSeconds);
  std::vector<PhonemeEvent> gated;
  size_t s = 0;
  for (const PhonemeEvent& e : events) {
    double at = e.start;
    if (keep_closures && VisemeOf(e.phoneme).viseme == "mouth_m") {
      gated.push_back(e);
      continue;
    }
    while (s < silent.size() && silent[s].end <= at) ++s;
    for (size_t k = s; k < silent.size() && silent[k].start < e.end; ++k) {
      const double quiet_start = std::max(at, silent[k].start);
      const double quiet_end = std::min(e.end, silent[k].end);
      if (quiet_start > at) gated.push_back({at, quiet_start, e.phoneme, e.gain});
      gated.push_back({quiet_start, quiet_end, "_"});
      at = quiet_end;
    }
    if (e.end > at) gated.push_back({at, e.end, e.phoneme, e.gain});
  }
  return Tiled(gated, double(samples.size()) / rate);
}

namespace {

bool IsSilent(const std::vector<float>& samples) {
  for (double rms : LoudnessEnvelope(samples, kRecognitionRate)) {
    if (rms >= kSilentRms) return false;
  }
  return true;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

}  // namespace

std::string PocketSphinxModelDir() {
  const char* dir = std::getenv("OMOKAGE_POCKETSPHINX_MODEL");
  return dir != nullptr && *dir != '\0' ? dir : kDebianModelDir;
}

bool HavePocketSphinxModel() {
  std::error_code ec;
  return std::filesystem::is_regular_file(AcousticModelDir() + "/mdef", ec) &&
         std::filesystem::is_regular_file(PhoneModelFile(), ec);
}

bool IsEnglishLanguage(const std::string& language) {
  if (language.size() < 2) return false;
  const bool en = std::tolower(static_cast<unsigned char>(language[0])) == 'e' &&
                  std::tolower(static_cast<unsigned char>(language[1])) == 'n';
  return en && (language.size() == 2 || language[2] == '-' || language[2] == '_');
}

std::string EspeakOfArpabet(const std::string& phone) {
  const auto& table = ArpabetTable();
  const auto it = table.find(phone);
  return it == table.end() ? "_" : it->second;
}

std::vector<PhonemeEvent> RecognisePhonemes(const std::vector<float>& samples) {
  if (samples.empty()) return {};
  const Decoder decoder = MakeDecoder();
  const auto piece = static_cast<size_t>(kRecognitionRate * kPieceSeconds);
  const auto slack = static_cast<size_t>(kRecognitionRate * kPieceSlackSeconds);
  std::vector<PhonemeEvent> events;
  size_t first = 0;
  while (first < samples.size()) {
    size_t end = samples.size();
    if (end - first > piece + slack) end = QuietCut(samples, first + piece);
    DecodePiece(decoder.get(), samples, first, end, &events);
    first = end;
  }
  return Tiled(events, double(samples.size()) / kRecognitionRate);
}

HeardTiming TimingFromAudio(const std::vector<float>& samples, const std::string& language) {
  HeardTiming heard;
  const double seconds = double(samples.size()) / kRecognitionRate;
  if (IsSilent(samples)) {
    heard.phonemes = {{0, seconds, "_"}};
    heard.note = "silent recording (nothing above -80 dB): the mouth stays at rest";
    return heard;
  }
  if (!IsEnglishLanguage(language) || !HavePocketSphinxModel()) {
    heard.phonemes = MouthOpeningEvents(samples, kRecognitionRate);
    heard.note = IsEnglishLanguage(language)
                     ? "mouth opening from loudness (no phonemes: PocketSphinx's en-us model is "
                       "not in " +
                           PocketSphinxModelDir() + "; install pocketsphinx-en-us)"
                     : "mouth opening from loudness (no phonemes: PocketSphinx hears English "
                       "only, and this line's language is " +
                           language + ")";
    return heard;
  }
  const std::vector<PhonemeEvent> recognised =
      GatedBySilence(RecognisePhonemes(samples), samples, kRecognitionRate);
  size_t spoken = 0;
  for (const PhonemeEvent& e : recognised) spoken += e.phoneme != "_";
  heard.phonemes = ScaledByLoudness(recognised, samples, kRecognitionRate);
  heard.note = "phonemes recognised from the audio by PocketSphinx (en-us allphone): " +
               std::to_string(spoken) + " phonemes in " + Seconds(seconds);
  return heard;
}

}  // namespace omokage
