// "Did you mean": the nearest of the words a place accepts, for messages
// about a misspelt command or key.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace twbmr {

// Insertions, deletions and substitutions that turn a into b.
std::size_t EditDistance(const std::string& a, const std::string& b);

// The candidate nearest to word, when it is near enough to be a slip (at
// most 2 edits, and fewer than half the word's letters); else empty.
std::string NearestWord(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace twbmr
