// "Did you mean ...?" for unknown names (command-line options, variables): the closest
// known name by edit distance (swapped neighbours count as one edit, letter case
// ignored), when it is close enough to be a likely typo.
#pragma once
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace geovm {

// Insertions, deletions, substitutions and swaps of two neighbours turning a into b
// (case-insensitive; Damerau's optimal string alignment distance).
inline size_t editDistance(std::string_view a, std::string_view b) {
  const auto eq = [](char x, char y) {
    return std::tolower((unsigned char)x) == std::tolower((unsigned char)y);
  };
  std::vector<size_t> prev2(b.size() + 1), prev(b.size() + 1), row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      row[j] =
          std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (eq(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && eq(a[i - 1], b[j - 2]) && eq(a[i - 2], b[j - 1]))
        row[j] = std::min(row[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev), std::swap(prev, row);
  }
  return prev[b.size()];
}

// The candidate closest to `name` within a third of its length (at least 1, at most 3
// edits), the first one on ties; "" when none is that close, and for names of fewer than
// 3 characters (any short name is close to another).
template <class Names>
std::string closestName(std::string_view name, const Names& candidates) {
  if (name.size() < 3) return "";
  const size_t limit = std::clamp<size_t>(name.size() / 3, 1, 3);
  std::string best;
  size_t bestDistance = limit + 1;
  for (const auto& c : candidates) {
    const std::string_view cv(c);
    if (cv == name) continue;
    const size_t d = editDistance(name, cv);
    if (d < bestDistance) bestDistance = d, best = std::string(cv);
  }
  return best;
}

// " (did you mean 'x'?)" for the closest candidate, "" when none is close.
template <class Names>
std::string didYouMean(std::string_view name, const Names& candidates) {
  const std::string best = closestName(name, candidates);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace geovm
