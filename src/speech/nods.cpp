#include "speech/nods.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "speech/visemes.h"

namespace omokage {
namespace {

// A syllable's nucleus, where stress shows as loudness: an espeak-ng vowel (its mnemonic
// starts with a vowel letter, or @, 3, 0 for the central and open ones); a viseme name or
// a cue shape symbol (timing files) counts when it opens the mouth most of the way.
bool IsVowel(const std::string& phoneme) {
  if (phoneme.empty()) return false;
  const bool named_shape = phoneme.rfind("mouth_", 0) == 0 || phoneme.rfind("rhubarb:", 0) == 0 ||
                           phoneme.rfind("blair:", 0) == 0;
  if (!named_shape)
    return std::string_view("aeiouyAEIOUVY@30").find(phoneme[0]) != std::string_view::npos;
  const VisemeTarget target = VisemeOf(phoneme);
  const bool open = target.viseme == "mouth_a" || target.viseme == "mouth_e" ||
                    target.viseme == "mouth_o" || target.viseme == "mouth_u";
  return open && target.strength >= 0.8;
}

struct Vowel {
  double start = 0;
  double rms = 0;
};

double RmsOver(const Sound& sound, double start, double end) {
  const auto first = static_cast<int64_t>(std::floor(start * sound.sample_rate));
  const auto count = std::max<int64_t>(1, static_cast<int64_t>((end - start) * sound.sample_rate));
  std::vector<float> samples(static_cast<size_t>(count));
  sound.Read(first, count, samples.data());
  double sum = 0;
  for (float s : samples) sum += double(s) * s;
  return std::sqrt(sum / double(count));
}

std::vector<Vowel> VowelsOf(const SpeechTrack& track) {
  std::vector<Vowel> vowels;
  for (const PhonemeEvent& e : track.phonemes) {
    if (IsVowel(e.phoneme)) vowels.push_back({e.start, RmsOver(track.sound, e.start, e.end)});
  }
  return vowels;
}

double LoudLevel(std::vector<Vowel> vowels) {
  std::vector<double> rms;
  for (const Vowel& v : vowels) rms.push_back(v.rms);
  const size_t at = rms.size() * 4 / 5;
  std::nth_element(rms.begin(), rms.begin() + at, rms.end());
  return rms[at];
}

}  // namespace

std::vector<double> StressedSyllables(const SpeechTrack& track) {
  std::vector<Vowel> vowels = VowelsOf(track);
  if (vowels.empty()) return {};
  const double loud = LoudLevel(vowels);
  std::sort(vowels.begin(), vowels.end(), [](const Vowel& a, const Vowel& b) {
    return a.rms > b.rms || (a.rms == b.rms && a.start < b.start);
  });
  std::vector<double> stresses;
  for (const Vowel& v : vowels) {
    if (v.rms < 0.8 * loud || v.rms <= 0) break;
    const bool clear = std::none_of(stresses.begin(), stresses.end(),
                                    [&](double s) { return std::abs(s - v.start) < kNodGap; });
    if (clear) stresses.push_back(v.start);
  }
  std::sort(stresses.begin(), stresses.end());
  return stresses;
}

double NodPitchAt(const std::vector<double>& stresses, double seconds, double amount) {
  constexpr double kLead = 0.1;  // the head moves just before the syllable it leans on
  const auto next = std::upper_bound(stresses.begin(), stresses.end(), seconds + kLead);
  if (next == stresses.begin()) return 0;
  const double u = (seconds - (*(next - 1) - kLead)) / kNodSeconds;
  if (u < 0 || u > 1) return 0;
  return -kNodDegrees * amount * 0.5 * (1 - std::cos(2 * std::numbers::pi * u));
}

}  // namespace omokage
