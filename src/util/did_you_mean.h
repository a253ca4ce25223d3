// Suggestions for misspelt names (options, keys, expressions).
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// The closest of `candidates` to `word` when it is close enough, else "".
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace omokage
