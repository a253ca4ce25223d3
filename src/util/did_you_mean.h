// Suggestions for misspelt names (options, keys, expressions).
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// The closest of `candidates` to `word` when it is close enough, else "".
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

/// "; did you mean 'GUESS'?" with DidYouMean's guess, or "" when there is none: the one
/// way messages suggest a name.
std::string DidYouMeanHint(const std::string& word, const std::vector<std::string>& candidates);

/// The names as "a, b, c": the one way messages list what is known.
std::string JoinedList(const std::vector<std::string>& names);

}  // namespace omokage
