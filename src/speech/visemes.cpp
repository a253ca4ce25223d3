// The phoneme table. espeak-ng's English mnemonics (espeak-ng phsource/ph_english), each
// with the viseme it is seen as and how far the mouth goes there:
//
//   viseme    mouth                        phonemes
//   mouth_a   open                         a aa a# A: A@ aI aU V @ (0.5) 3: (0.6) h (0.4)
//   mouth_e   wide, teeth near             e E e@ eI i i: I I2 i@ j s z S Z tS dZ k g N
//                                          n (0.5) r- t d (0.5) consonants 0.4..0.5
//   mouth_o   round, open                  0 O O: O@ oU OI o r (0.5)
//   mouth_u   round, small (pucker)        u u: U U@ w
//   mouth_m   lips closed                  m b p
//   mouth_f   lower lip to upper teeth     f v
//   mouth_l   tongue up behind the teeth   l L T D (th)
//   rest      none (the keyframed mouth)   _ _: _! ; (pauses) and empty names
//
// A mnemonic not in the table falls back by its first character (vowel letters by
// their shape, labials closed, ...), so every espeak-ng language gets a mouth.
#include "speech/visemes.h"

#include <unordered_map>

namespace omokage {
namespace {

const std::unordered_map<std::string, VisemeTarget>& EnglishTable() {
  static const auto* table = new std::unordered_map<std::string, VisemeTarget>{
      // Open vowels.
      {"a", {"mouth_a", 1.0}},
      {"aa", {"mouth_a", 1.0}},
      {"a#", {"mouth_a", 0.8}},
      {"A:", {"mouth_a", 1.0}},
      {"A@", {"mouth_a", 1.0}},
      {"aI", {"mouth_a", 1.0}},
      {"aU", {"mouth_a", 1.0}},
      {"V", {"mouth_a", 0.8}},
      {"@", {"mouth_a", 0.5}},
      {"@L", {"mouth_l", 0.7}},
      {"@5", {"mouth_a", 0.5}},
      {"3:", {"mouth_e", 0.6}},
      {"3", {"mouth_e", 0.6}},
      {"h", {"mouth_a", 0.4}},
      // Wide vowels and the consonants seen with teeth near together.
      {"e", {"mouth_e", 1.0}},
      {"E", {"mouth_e", 1.0}},
      {"e@", {"mouth_e", 1.0}},
      {"eI", {"mouth_e", 1.0}},
      {"i", {"mouth_e", 0.8}},
      {"i:", {"mouth_e", 1.0}},
      {"I", {"mouth_e", 0.8}},
      {"I2", {"mouth_e", 0.7}},
      {"i@", {"mouth_e", 0.8}},
      {"I#", {"mouth_e", 0.7}},
      {"j", {"mouth_e", 0.6}},
      {"s", {"mouth_e", 0.5}},
      {"z", {"mouth_e", 0.5}},
      {"S", {"mouth_e", 0.6}},
      {"Z", {"mouth_e", 0.6}},
      {"tS", {"mouth_e", 0.6}},
      {"dZ", {"mouth_e", 0.6}},
      {"k", {"mouth_e", 0.4}},
      {"g", {"mouth_e", 0.4}},
      {"N", {"mouth_e", 0.4}},
      {"n", {"mouth_e", 0.5}},
      {"t", {"mouth_e", 0.5}},
      {"d", {"mouth_e", 0.5}},
      {"t#", {"mouth_e", 0.5}},
      {"?", {"mouth_e", 0.3}},
      {"x", {"mouth_e", 0.4}},
      // Round vowels.
      {"0", {"mouth_o", 1.0}},
      {"O", {"mouth_o", 1.0}},
      {"O:", {"mouth_o", 1.0}},
      {"O@", {"mouth_o", 1.0}},
      {"oU", {"mouth_o", 1.0}},
      {"OI", {"mouth_o", 1.0}},
      {"o", {"mouth_o", 1.0}},
      {"o@", {"mouth_o", 1.0}},
      {"r", {"mouth_o", 0.5}},
      {"r-", {"mouth_o", 0.5}},
      // Pucker.
      {"u", {"mouth_u", 0.9}},
      {"u:", {"mouth_u", 1.0}},
      {"U", {"mouth_u", 0.8}},
      {"U@", {"mouth_u", 0.9}},
      {"w", {"mouth_u", 0.8}},
      // Lips.
      {"m", {"mouth_m", 1.0}},
      {"b", {"mouth_m", 1.0}},
      {"p", {"mouth_m", 1.0}},
      {"f", {"mouth_f", 1.0}},
      {"v", {"mouth_f", 1.0}},
      // Tongue.
      {"l", {"mouth_l", 1.0}},
      {"L", {"mouth_l", 1.0}},
      {"T", {"mouth_l", 0.8}},
      {"D", {"mouth_l", 0.8}},
      // Pauses.
      {"_", {"rest", 0.0}},
      {"_:", {"rest", 0.0}},
      {"_!", {"rest", 0.0}},
      {"_^_", {"rest", 0.0}},
      {";", {"rest", 0.0}},
  };
  return *table;
}

// Fallback for other languages: the class of the first character of the mnemonic.
VisemeTarget ByFirstLetter(char c) {
  switch (c) {
    case 'a':
    case 'A':
    case 'V':
    case '&':
      return {"mouth_a", 0.9};
    case '@':
      return {"mouth_a", 0.5};
    case 'e':
    case 'E':
    case 'i':
    case 'I':
    case 'y':
    case 'Y':
    case '3':
      return {"mouth_e", 0.8};
    case 'o':
    case 'O':
    case '0':
    case 'Q':
      return {"mouth_o", 0.9};
    case 'u':
    case 'U':
    case 'w':
    case 'W':
      return {"mouth_u", 0.8};
    case 'm':
    case 'b':
    case 'p':
    case 'B':
      return {"mouth_m", 1.0};
    case 'f':
    case 'v':
    case 'F':
      return {"mouth_f", 1.0};
    case 'l':
    case 'L':
    case 'T':
    case 'D':
      return {"mouth_l", 0.8};
    case '_':
    case ';':
    case '\0':
    case ' ':
      return {"rest", 0.0};
    default:
      return {"mouth_e", 0.4};  // other consonants: teeth near together
  }
}

bool IsVisemeName(const std::string& name) {
  static const char* const kNames[] = {"mouth_a", "mouth_e", "mouth_o", "mouth_u",
                                       "mouth_m", "mouth_f", "mouth_l"};
  for (const char* n : kNames) {
    if (name == n) return true;
  }
  return false;
}

}  // namespace

VisemeTarget VisemeOf(const std::string& phoneme) {
  if (phoneme == "rest") return {"rest", 0.0};
  if (IsVisemeName(phoneme)) return {phoneme, 1.0};
  const auto& table = EnglishTable();
  if (auto it = table.find(phoneme); it != table.end()) return it->second;
  // espeak-ng adds length and stress marks in some languages ("a:", "e#"): try the stem.
  if (phoneme.size() > 1) {
    if (auto it = table.find(phoneme.substr(0, 1)); it != table.end()) return it->second;
  }
  return ByFirstLetter(phoneme.empty() ? '\0' : phoneme[0]);
}

}  // namespace omokage
