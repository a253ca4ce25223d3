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
// Animators' mouth shapes (docs/mouth-cues.md) map to the same visemes: Rhubarb's B and
// Preston Blair's "etc" (teeth near together, most consonants) are mouth_e at half
// strength, as espeak-ng's n, s, t and d are here.
//
// A mnemonic not in the table falls back by its first character (vowel letters by
// their shape, labials closed, ...), so every espeak-ng language gets a mouth.
#include "speech/visemes.h"

#include <cctype>
#include <cmath>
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

struct CueShape {
  const char* name;
  VisemeTarget target;
};

// The tables of docs/mouth-cues.md, in the order the tools list their shapes.
const std::vector<CueShape>& CueShapeTable(CueShapes set) {
  static const auto* rhubarb = new std::vector<CueShape>{
      {"A", {"mouth_m", 1.0}}, {"B", {"mouth_e", 0.5}}, {"C", {"mouth_e", 1.0}},
      {"D", {"mouth_a", 1.0}}, {"E", {"mouth_o", 1.0}}, {"F", {"mouth_u", 1.0}},
      {"G", {"mouth_f", 1.0}}, {"H", {"mouth_l", 1.0}}, {"X", {"rest", 0.0}},
  };
  static const auto* blair = new std::vector<CueShape>{
      {"AI", {"mouth_a", 1.0}}, {"E", {"mouth_e", 1.0}},   {"O", {"mouth_o", 1.0}},
      {"U", {"mouth_u", 1.0}},  {"etc", {"mouth_e", 0.5}}, {"L", {"mouth_l", 1.0}},
      {"WQ", {"mouth_u", 1.0}}, {"MBP", {"mouth_m", 1.0}}, {"FV", {"mouth_f", 1.0}},
      {"rest", {"rest", 0.0}},
  };
  return set == CueShapes::kRhubarb ? *rhubarb : *blair;
}

bool SameIgnoringCase(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

constexpr const char* kRhubarbPrefix = "rhubarb:";
constexpr const char* kBlairPrefix = "blair:";

}  // namespace

const std::vector<std::string>& CueShapeNames(CueShapes set) {
  const auto names_of = [](CueShapes of) {
    auto* names = new std::vector<std::string>;
    for (const CueShape& shape : CueShapeTable(of)) names->push_back(shape.name);
    return names;
  };
  static const auto* rhubarb = names_of(CueShapes::kRhubarb);
  static const auto* blair = names_of(CueShapes::kPrestonBlair);
  return set == CueShapes::kRhubarb ? *rhubarb : *blair;
}

std::optional<VisemeTarget> CueShapeTarget(CueShapes set, const std::string& name) {
  for (const CueShape& shape : CueShapeTable(set)) {
    const bool match =
        set == CueShapes::kRhubarb ? name == shape.name : SameIgnoringCase(name, shape.name);
    if (match) return shape.target;
  }
  return std::nullopt;
}

std::string CueShapeOf(CueShapes set, const VisemeTarget& target) {
  const std::vector<CueShape>& table = CueShapeTable(set);
  const bool silent = target.viseme == "rest" || !(target.strength > 0);
  const CueShape* best = &table.back();  // X or rest
  double best_distance = INFINITY;
  for (const CueShape& shape : table) {
    if (silent || shape.target.viseme != target.viseme) continue;
    const double distance = std::abs(shape.target.strength - target.strength);
    if (distance < best_distance) {
      best = &shape;
      best_distance = distance;
    }
  }
  return best->name;
}

std::string CueShapeSymbol(CueShapes set, const std::string& name) {
  return (set == CueShapes::kRhubarb ? kRhubarbPrefix : kBlairPrefix) + name;
}

VisemeTarget VisemeOf(const std::string& phoneme) {
  if (phoneme == "rest") return {"rest", 0.0};
  for (const auto& [prefix, set] : {std::pair{kRhubarbPrefix, CueShapes::kRhubarb},
                                    std::pair{kBlairPrefix, CueShapes::kPrestonBlair}}) {
    const std::string p = prefix;
    if (phoneme.rfind(p, 0) != 0) continue;
    if (auto target = CueShapeTarget(set, phoneme.substr(p.size()))) return *target;
  }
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
