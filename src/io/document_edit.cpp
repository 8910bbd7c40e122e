#include "io/document_edit.hpp"

#include <algorithm>
#include <charconv>

#include "io/input_error.hpp"
#include "io/toml_document.hpp"
#include "io/toml_prescan.hpp"

namespace labrador::io {
namespace {

InputProblem edit_problem(const Assignment& a, std::string problem, std::string expected) {
  InputProblem p;
  p.file = a.value.origin.file;
  p.line = a.value.origin.line;
  p.column = a.value.origin.column;
  p.key = a.key;
  p.value = node_text(a.value);
  p.problem = std::move(problem);
  p.expected = std::move(expected);
  return p;
}

// The member `key` of table `t`, added (as an empty table) when absent.
Node& member(Node& t, const std::string& key, const Origin& origin) {
  for (auto& [k, v] : t.members) {
    if (k == key) return v;
  }
  t.members.emplace_back(key, table_node(origin));
  return t.members.back().second;
}

}  // namespace

Assignment parse_assignment(std::string_view text, const std::string& source) {
  const std::size_t eq = text.find('=');
  Assignment a;
  a.value.origin = {source, 0, 0};
  if (eq == std::string_view::npos || eq == 0) {
    a.key = std::string(text);
    throw InputError({edit_problem(a, "no '='", "KEY=VALUE, e.g. environment.initial_speed=\"60 mph\"")});
  }
  a.key = std::string(text.substr(0, eq));
  const std::string value(text.substr(eq + 1));
  try {
    Node doc = parse_toml_document("v = " + value, source);
    if (doc.members.size() == 1 && doc.members.front().first == "v") a.value = std::move(doc.members.front().second);
  } catch (const InputError&) {
    // Not a TOML value: the text itself, as a string.
  }
  if (a.value.kind == Node::Kind::null) {
    a.value.kind = Node::Kind::string;
    a.value.string = value;
  }
  a.value.origin = {source, 0, 0};
  return a;
}

void assign(Node& root, const Assignment& a) {
  // Each part may create a table: a path of 100 000 parts would nest the tree that deep.
  const auto parts =
      static_cast<std::size_t>(std::count_if(a.key.begin(), a.key.end(), [](char c) { return c == '.' || c == '['; })) +
      1;
  if (parts > max_key_parts) {
    throw InputError({edit_problem(a, "a key path of " + std::to_string(parts) + " parts",
                                   "at most " + std::to_string(max_key_parts) + " parts, as the keys of a scenario")});
  }
  Node* node = &root;
  std::size_t pos = 0;
  const std::string& path = a.key;
  while (true) {
    const std::size_t end = path.find_first_of(".[", pos);
    const std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (key.empty()) throw InputError({edit_problem(a, "an empty key in the path", "a dotted key path")});
    if (!node->is_table()) {
      throw InputError({edit_problem(a, "'" + path.substr(0, pos - 1) + "' is not a table", "a key path of the file")});
    }
    pos = end == std::string::npos ? path.size() : end;
    const bool leaf = pos == path.size();
    if (leaf) {
      member(*node, key, a.value.origin) = a.value;
      return;
    }
    node = &member(*node, key, a.value.origin);
    while (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      std::size_t index = 0;
      const char* first = path.data() + pos + 1;
      const char* last = close == std::string::npos ? first : path.data() + close;
      const auto [ptr, ec] = std::from_chars(first, last, index);
      if (close == std::string::npos || ec != std::errc() || ptr != last) {
        throw InputError({edit_problem(a, "a bad index", "an index from 0 in brackets, e.g. adhesion[1]")});
      }
      if (!node->is_array() || index >= node->items.size()) {
        const std::string array = path.substr(0, pos);
        const std::string have = node->is_array() ? std::to_string(node->items.size()) + " item(s)" : "no array";
        throw InputError({edit_problem(a, "'" + array + "' has " + have, "an index of an item the file has (from 0)")});
      }
      node = &node->items[index];
      pos = close + 1;
    }
    if (pos == path.size()) {
      *node = a.value;
      return;
    }
    if (path[pos] != '.') throw InputError({edit_problem(a, "a bad key path", "KEY.KEY[INDEX].KEY")});
    ++pos;
  }
}

void assign_all(Node& root, const std::vector<Assignment>& edits) {
  for (const Assignment& a : edits) assign(root, a);
}

}  // namespace labrador::io
