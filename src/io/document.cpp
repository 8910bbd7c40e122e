#include "io/document.hpp"

#include <charconv>
#include <cmath>

namespace labrador::io {

const Node* Node::find(std::string_view key) const noexcept {
  for (const auto& [k, v] : members) {
    if (k == key) return &v;
  }
  return nullptr;
}

Node::Node() = default;
Node::Node(const Node&) = default;
Node::Node(Node&&) noexcept = default;
Node& Node::operator=(const Node&) = default;
Node& Node::operator=(Node&&) noexcept = default;
Node::~Node() = default;

Node table_node(Origin origin) {
  Node n;
  n.kind = Node::Kind::table;
  n.origin = std::move(origin);
  return n;
}

std::string node_text(const Node& n) {
  switch (n.kind) {
    case Node::Kind::null:
      return "null";
    case Node::Kind::boolean:
      return n.boolean ? "true" : "false";
    case Node::Kind::integer:
      return std::to_string(n.integer);
    case Node::Kind::floating: {
      if (std::isnan(n.floating)) return "nan";
      if (std::isinf(n.floating)) return n.floating < 0 ? "-inf" : "inf";
      char buf[32];
      const auto end = std::to_chars(buf, buf + sizeof buf, n.floating).ptr;
      std::string text(buf, end);
      if (text.find_first_of(".e") == std::string::npos) text += ".0";
      return text;
    }
    case Node::Kind::string:
      return "\"" + n.string + "\"";
    case Node::Kind::other:
      return n.string;
    case Node::Kind::array: {
      std::string s = "[";
      for (const Node& e : n.items) s += (s.size() > 1 ? ", " : "") + node_text(e);
      return s + "]";
    }
    case Node::Kind::table:
      return "{…}";
  }
  return {};
}

}  // namespace labrador::io
