// espeak-ng phonemes to visemes: the mouth shape each phoneme is seen as.
#pragma once

#include <string>

namespace omokage {

/// A viseme and how far the mouth goes into it (strength 0..1; 0 for rest).
struct VisemeTarget {
  std::string viseme;  ///< "rest", "mouth_a", "mouth_e", "mouth_o", "mouth_u", "mouth_m",
                       ///< "mouth_f", "mouth_l"
  double strength = 0;
};

/// The viseme of an espeak-ng phoneme mnemonic (English table in visemes.cpp; other
/// languages fall back by the class of the mnemonic's first letter). A viseme name given
/// directly (as in a timing file) maps to itself at full strength.
VisemeTarget VisemeOf(const std::string& phoneme);

}  // namespace omokage
