// io/document_writer.hpp — a parameter struct as a document tree, every value in SI.
//
// A visitor of the field list that writes each field (defaults included, so
// the resolved echo records exactly what ran) into a table node; the TOML and
// JSON writers (io/toml_document, io/json_document) turn that into text.
// Reading the text back gives the same struct, and so a bit-identical run.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/fields.hpp"
#include "io/document.hpp"

namespace labrador::io {

class DocumentWriter {
 public:
  explicit DocumentWriter(Node& table) : table_(table) {}

  // A non-finite value is never read (no bound admits one): it can only be a
  // field's default meaning "none" (an open track end, no sanding speed
  // limit), so it is left out and reading the echo back restores it.
  void quantity(double& x, const Field& f, Bounds) {
    if (std::isfinite(x)) put(f, floating(x));
  }
  void optional_quantity(std::optional<double>& x, const Field& f, Bounds) {
    if (x) put(f, floating(*x));
  }
  void integer(int& x, const Field& f, int, int) { put(f, integral(x)); }
  void flag(bool& x, const Field& f) {
    Node n;
    n.kind = Node::Kind::boolean;
    n.boolean = x;
    put(f, std::move(n));
  }
  void text(std::string& x, const Field& f) { put(f, string(x)); }
  void text_list(std::vector<std::string>& x, const Field& f) { put(f, array(x, string)); }
  void quantity_list(std::vector<double>& x, const Field& f, Bounds) { put(f, array(x, floating)); }
  void integer_list(std::vector<int>& x, const Field& f, int, int) { put(f, array(x, integral)); }
  void check(bool, std::string_view, std::string_view) {}

  template <class E>
  void choice(E& x, const Field& f, std::span<const Choice<E>> choices) {
    for (const Choice<E>& c : choices) {
      if (c.value == x) put(f, string(std::string(c.name)));
    }
  }
  template <class T>
  void table(T& x, const Field& f) {
    Node sub = table_node({});
    DocumentWriter w(sub);
    visit(w, x);
    put(f, std::move(sub));
  }
  template <class T>
  void table_list(std::vector<T>& x, const Field& f) {
    Node a;
    a.kind = Node::Kind::array;
    for (T& item : x) {
      Node sub = table_node({});
      DocumentWriter w(sub);
      visit(w, item);
      a.items.push_back(std::move(sub));
    }
    put(f, std::move(a));
  }

 private:
  static Node floating(double x) {
    Node n;
    n.kind = Node::Kind::floating;
    n.floating = x;
    return n;
  }
  static Node integral(int x) {
    Node n;
    n.kind = Node::Kind::integer;
    n.integer = static_cast<std::int64_t>(x);
    return n;
  }
  static Node string(const std::string& x) {
    Node n;
    n.kind = Node::Kind::string;
    n.string = x;
    return n;
  }
  template <class E, class Make>
  static Node array(const std::vector<E>& x, Make make) {
    Node n;
    n.kind = Node::Kind::array;
    for (const E& e : x) n.items.push_back(make(e));
    return n;
  }
  void put(const Field& f, Node n) { table_.members.emplace_back(std::string(f.key), std::move(n)); }

  Node& table_;
};

}  // namespace labrador::io
