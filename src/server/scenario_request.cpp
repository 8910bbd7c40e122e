#include "server/scenario_request.hpp"

#include "io/json_document.hpp"
#include "io/toml_document.hpp"

namespace labrador::server {
namespace {

// How problems name a request's scenario (InputProblem::file).
constexpr std::string_view json_source = "request scenario (JSON)";
constexpr std::string_view toml_source = "request scenario (TOML)";

}  // namespace

nlohmann::json parse_body(std::string_view body) {
  try {
    return io::parse_json_text<nlohmann::json>(body);
  } catch (const io::JsonTextError& e) {
    const std::string at = e.byte() ? " at byte " + std::to_string(*e.byte()) : "";
    throw RequestError(400, "the request body: " + std::string(e.what()) + at + "; expected " + e.expected());
  }
}

io::Node scenario_document(const nlohmann::json& body) {
  if (!body.is_object()) throw RequestError(400, "the request body must be a JSON object");
  const bool has_scenario = body.contains("scenario");
  const bool has_toml = body.contains("toml");
  if (has_scenario == has_toml) {
    throw RequestError(
        400, R"(the request body must hold one of "scenario" (a scenario's JSON form) or "toml" (its TOML text))");
  }
  if (has_toml) {
    if (!body["toml"].is_string())
      throw RequestError(400, R"("toml" must be a string holding the scenario's TOML text)");
    return io::parse_toml_document(body["toml"].get<std::string>(), std::string(toml_source));
  }
  if (!body["scenario"].is_object())
    throw RequestError(400, R"("scenario" must be a JSON object: the scenario's JSON form)");
  return io::parse_json_document(body["scenario"].dump(), std::string(json_source));
}

io::LoadedScenario load_request(const io::Node& document, const std::vector<io::Assignment>& edits) {
  io::Node edited = document;
  io::assign_all(edited, edits);
  return io::load_scenario_document(edited, edited.origin.file);
}

io::Node value_node(const nlohmann::json& value, const std::string& where) {
  const io::Node wrapper = io::parse_json_document(nlohmann::json{{"value", value}}.dump(), where);
  return *wrapper.find("value");
}

std::string page_message(const io::InputProblem& p) {
  if (p.file != json_source && p.file != toml_source) return p.message();
  io::InputProblem bare = p;
  bare.file.clear();
  bare.line = 0;
  bare.warning = false;
  // message() of a problem with no file starts ": ".
  const std::string text = bare.message().substr(2);
  return p.line > 0 ? "line " + std::to_string(p.line) + ", column " + std::to_string(p.column) + ": " + text : text;
}

nlohmann::json problems_json(const io::InputError& e) {
  nlohmann::json problems = nlohmann::json::array();
  for (const io::InputProblem& p : e.problems()) problems.push_back({{"path", p.key}, {"message", page_message(p)}});
  const std::string first = e.problems().empty() ? std::string(e.what()) : page_message(e.problems().front());
  return {{"ok", false}, {"error", first}, {"problems", problems}};
}

}  // namespace labrador::server
