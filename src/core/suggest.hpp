// core/suggest.hpp — "did you mean …?" for a name that is not one of the known ones.
//
// A misspelt key, preset, adhesion condition, signal or library name is
// refused; the message names the known one it is closest to, by the
// Damerau–Levenshtein distance (optimal string alignment: insertions,
// deletions, substitutions and swaps of two neighbours, each costing 1), but
// only when that one is close — distance ≤ max(2, length/3) of the longer
// name, and less than the length of the shorter — so an unrelated word gets
// no suggestion rather than a silly one. A name that begins with the word and
// a separator ("class158" of "class158-tare") is preferred to any of those.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace labrador {

// Edits that turn `a` into `b` (bytes; names are ASCII).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, fed one at a time (any container of names).
class ClosestName {
 public:
  explicit ClosestName(std::string_view word) : word_(word) {}

  void consider(std::string_view candidate);
  // The closest candidate if it is close enough; ties go to the first considered.
  [[nodiscard]] std::optional<std::string> best() const;

 private:
  std::string word_;
  std::string best_;
  std::size_t distance_ = 0;
  bool any_ = false;
  bool first_part_ = false;  // best_ begins with the word
};

// best() of the names in `candidates` (strings, string_views, …).
template <class Names>
std::optional<std::string> closest_name(std::string_view word, const Names& candidates) {
  ClosestName c(word);
  for (const auto& name : candidates) c.consider(name);
  return c.best();
}

}  // namespace labrador
