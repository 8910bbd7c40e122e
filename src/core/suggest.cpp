#include "core/suggest.hpp"

#include <algorithm>
#include <vector>

namespace labrador {

// Optimal string alignment distance, three rows of the dynamic programme.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> before(b.size() + 1);  // row i − 2
  std::vector<std::size_t> last(b.size() + 1);    // row i − 1
  std::vector<std::size_t> row(b.size() + 1);     // row i
  for (std::size_t j = 0; j <= b.size(); ++j) last[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = last[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, substitute});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, last);
    std::swap(last, row);
  }
  return last[b.size()];
}

void ClosestName::consider(std::string_view candidate) {
  // The word as the first part of a name ("class158" of "class158-tare") is
  // what was meant, however far the edit distance: it wins over any other.
  const bool part = candidate.size() > word_.size() && candidate.starts_with(word_) &&
                    std::string_view("-_./").find(candidate[word_.size()]) != std::string_view::npos;
  if (part) {
    if (!first_part_) best_ = std::string(candidate);
    first_part_ = any_ = true;
    return;
  }
  if (first_part_) return;
  // A name far longer or shorter than the word cannot be close: skip the programme.
  const std::size_t longer = std::max(word_.size(), candidate.size());
  const std::size_t limit = std::max<std::size_t>(2, longer / 3);
  const std::size_t gap = longer - std::min(word_.size(), candidate.size());
  if (gap > limit || candidate == word_) return;
  const std::size_t d = edit_distance(word_, candidate);
  // A name that shares nothing with the word ("x" for "A") is no suggestion.
  if (d > limit || d >= longer - gap || (any_ && d >= distance_)) return;
  best_ = std::string(candidate);
  distance_ = d;
  any_ = true;
}

std::optional<std::string> ClosestName::best() const {
  if (!any_) return std::nullopt;
  return best_;
}

}  // namespace labrador
