#include "io/summary_json.hpp"

namespace labrador::io {
namespace {

class JsonWriter {
 public:
  explicit JsonWriter(nlohmann::json& out) : out_(out) {}

  void number(const double& x, const OutputField& f) { out_[key(f)] = x; }
  void count(const int& n, const OutputField& f) { out_[key(f)] = n; }
  void index(const std::size_t& i, const OutputField& f) { out_[key(f)] = i + 1; }
  void index_list(const std::vector<std::size_t>& list, const OutputField& f) {
    nlohmann::json& a = out_[key(f)] = nlohmann::json::array();
    for (const std::size_t i : list) a.push_back(i + 1);
  }
  void flag(const bool& b, const OutputField& f) { out_[key(f)] = b; }
  void text(const std::string& t, const OutputField& f) { out_[key(f)] = t; }
  template <class E>
  void choice(const E& e, const OutputField& f, std::span<const Choice<E>> choices) {
    for (const Choice<E>& c : choices) {
      if (c.value == e) out_[key(f)] = c.name;
    }
  }
  void optional_number(const std::optional<double>& x, const OutputField& f) {
    if (x) number(*x, f);
  }
  void optional_flag(const std::optional<bool>& b, const OutputField& f) {
    if (b) flag(*b, f);
  }
  void optional_text(const std::optional<std::string>& t, const OutputField& f) {
    if (t) out_[key(f)] = *t;
  }
  template <class T>
  void table(const T& t, const OutputField& f) {
    JsonWriter inner(out_[key(f)] = nlohmann::json::object());
    visit(inner, t);
  }
  template <class T>
  void table_list(const std::vector<T>& list, const OutputField& f) {
    nlohmann::json& a = out_[key(f)] = nlohmann::json::array();
    for (const T& t : list) {
      nlohmann::json item = nlohmann::json::object();
      JsonWriter inner(item);
      visit(inner, t);
      a.push_back(std::move(item));
    }
  }

 private:
  static std::string key(const OutputField& f) { return std::string(f.key); }
  nlohmann::json& out_;
};

}  // namespace

nlohmann::json summary_json(const RunSummary& s) {
  nlohmann::json j = nlohmann::json::object();
  JsonWriter writer(j);
  visit(writer, s);
  return j;
}

}  // namespace labrador::io
