// "Did you mean ...?": the closest known name to a mistyped one, for every
// front end that refuses a name (subcommands, flags, YAML keys).
#pragma once

#include <string>
#include <vector>

namespace mpcg {

/// The closest of `candidates` to `word` by edit distance, if close
/// enough to be a typo (at most a third of its length, at least 1, at
/// most 3 edits; a leading "--" is not counted); "" otherwise.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// Levenshtein distance: insertions, deletions and substitutions.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace mpcg
