#include "io/json_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"

namespace labrador::io {
namespace {

// Keys stay in document order, so problems and the echo follow the file.
using J = nlohmann::ordered_json;

Node from_json(const J& j, const std::string& source) {
  Node n;
  n.origin.file = source;
  switch (j.type()) {
    case J::value_t::object:
      n.kind = Node::Kind::table;
      for (const auto& [key, value] : j.items()) n.members.emplace_back(key, from_json(value, source));
      break;
    case J::value_t::array:
      n.kind = Node::Kind::array;
      for (const J& e : j) n.items.push_back(from_json(e, source));
      break;
    case J::value_t::boolean:
      n.kind = Node::Kind::boolean;
      n.boolean = j.get<bool>();
      break;
    case J::value_t::number_integer:
      n.kind = Node::Kind::integer;
      n.integer = j.get<std::int64_t>();
      break;
    case J::value_t::number_unsigned:
      if (j.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        n.kind = Node::Kind::integer;
        n.integer = j.get<std::int64_t>();
        break;
      }
      [[fallthrough]];
    case J::value_t::number_float:
      n.kind = Node::Kind::floating;
      n.floating = j.get<double>();
      break;
    case J::value_t::string:
      n.kind = Node::Kind::string;
      n.string = j.get<std::string>();
      break;
    default:
      break;  // null (and nlohmann's binary, which a text never holds)
  }
  return n;
}

J to_json(const Node& n) {
  switch (n.kind) {
    case Node::Kind::boolean:
      return n.boolean;
    case Node::Kind::integer:
      return n.integer;
    case Node::Kind::floating:
      if (std::isinf(n.floating)) return n.floating < 0 ? "-inf" : "inf";
      return n.floating;
    case Node::Kind::string:
    case Node::Kind::other:
      return n.string;
    case Node::Kind::array: {
      J a = J::array();
      for (const Node& e : n.items) a.push_back(to_json(e));
      return a;
    }
    case Node::Kind::table: {
      J t = J::object();
      for (const auto& [key, value] : n.members) t[key] = to_json(value);
      return t;
    }
    case Node::Kind::null:
      break;
  }
  return nullptr;
}

// Nesting deeper than this is refused while parsing, as toml++ refuses TOML
// nested deeper than 256 (TOML_MAX_NESTED_VALUES): a scenario needs a few
// levels, and from_json's recursion over 100 000 levels overflows the stack.
constexpr int max_nesting = 256;
struct TooDeep {};

InputProblem problem_in(const std::string& source, std::string problem, std::string expected) {
  InputProblem p;
  p.file = source;
  p.problem = std::move(problem);
  p.expected = std::move(expected);
  return p;
}

}  // namespace

Node parse_json_document(std::string_view text, const std::string& source) {
  const auto limit_nesting = [](int depth, J::parse_event_t, J&) {
    if (depth > max_nesting) throw TooDeep{};
    return true;
  };
  try {
    return from_json(J::parse(text, limit_nesting), source);
  } catch (const TooDeep&) {
    throw InputError(
        {problem_in(source, "arrays or objects nested more than " + std::to_string(max_nesting) + " levels deep",
                    "a valid scenario document")});
  } catch (const J::out_of_range& e) {
    // A number beyond the range of a double ("1e400").
    throw InputError({problem_in(source, std::string("JSON number out of range: ") + e.what(),
                                 "numbers within the range of a double (±1.8e308)")});
  } catch (const J::parse_error& e) {
    // e.byte counts from 1 and points just past the offending character.
    const std::size_t at = std::min(e.byte == 0 ? 0 : e.byte - 1, text.size());
    const std::string_view before = text.substr(0, at);
    InputProblem p;
    p.file = source;
    p.line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    p.column = static_cast<int>(at - (before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1)) + 1;
    p.problem = std::string("JSON syntax error: ") + e.what();
    p.expected = "a valid JSON document";
    throw InputError({p});
  }
}

std::string json_text(const Node& document) { return to_json(document).dump(2) + "\n"; }

}  // namespace labrador::io
