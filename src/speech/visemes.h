// espeak-ng phonemes to visemes: the mouth shape each phoneme is seen as.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace omokage {

/// A viseme and how far the mouth goes into it (strength 0..1; 0 for rest).
struct VisemeTarget {
  std::string viseme;  ///< "rest", "mouth_a", "mouth_e", "mouth_o", "mouth_u", "mouth_m",
                       ///< "mouth_f", "mouth_l"
  double strength = 0;
};

/// The two sets of mouth shapes animators' tools use (docs/mouth-cues.md): Rhubarb Lip
/// Sync's A-H and X, and Preston Blair's names as Papagayo and Moho write them (AI, E, O,
/// U, etc, L, WQ, MBP, FV, rest).
enum class CueShapes { kRhubarb, kPrestonBlair };

/// The names of a shape set, in table order ("A", ..., "X"; "AI", ..., "rest").
const std::vector<std::string>& CueShapeNames(CueShapes set);

/// The viseme a shape of `set` is seen as (Rhubarb letters exactly; Preston Blair names
/// in any case); nullopt when `name` is not one of the set's shapes.
std::optional<VisemeTarget> CueShapeTarget(CueShapes set, const std::string& name);

/// The shape of `set` nearest `target`: the one of the same viseme whose strength is
/// nearest (ties: the first in table order); "X" or "rest" for no mouth shape.
std::string CueShapeOf(CueShapes set, const VisemeTarget& target);

/// The symbol a timing event holds for a shape, as VisemeOf reads it: "rhubarb:B",
/// "blair:MBP" (frame data shows it as the phoneme).
std::string CueShapeSymbol(CueShapes set, const std::string& name);

/// The viseme of an espeak-ng phoneme mnemonic (English table in visemes.cpp; other
/// languages fall back by the class of the mnemonic's first letter). A viseme name given
/// directly (as in a timing file) maps to itself at full strength, and a shape symbol
/// ("rhubarb:B", "blair:MBP", see CueShapeSymbol) to its shape's viseme.
VisemeTarget VisemeOf(const std::string& phoneme);

}  // namespace omokage
