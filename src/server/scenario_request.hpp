// server/scenario_request.hpp — a scenario as a request sends it.
//
// A body is {"scenario": <the JSON form of a scenario file>} or {"toml":
// "<TOML text>"} (docs/workbench.md), read into a document tree and loaded by
// io/scenario_loader exactly as `labrador run` loads a file, so a scenario
// checks, resolves and runs the same from either front end. Problems come
// back as the loader's InputError; a body that is not of that shape throws
// RequestError (HTTP 400).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/document.hpp"
#include "io/document_edit.hpp"
#include "io/input_error.hpp"
#include "io/scenario_loader.hpp"

namespace labrador::server {

// A request the server cannot act on, with the HTTP status that says why.
class RequestError : public std::runtime_error {
 public:
  RequestError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  [[nodiscard]] int status() const noexcept { return status_; }

 private:
  int status_;
};

// The body as JSON, within the limits of every JSON labrador reads
// (io/json_document.hpp: nesting, numbers, UTF-8); throws RequestError(400)
// naming what is wrong and where.
nlohmann::json parse_body(std::string_view body);

// The scenario document of a body ("scenario" or "toml" member). Throws
// RequestError for a body with neither, InputError for a TOML syntax error.
io::Node scenario_document(const nlohmann::json& body);

// The scenario of a body with `edits` applied, resolved and compiled.
io::LoadedScenario load_request(const io::Node& document, const std::vector<io::Assignment>& edits = {});

// A JSON value as a document node, for a sweep's values; `where` names it in errors.
io::Node value_node(const nlohmann::json& value, const std::string& where);

// A problem as the page shows it: in the request's own scenario (JSON or
// TOML) without the internal source name — "line L, column C: " for TOML —
// and without "warning: " (the page says it is one); any other file's
// problems (a library scenario, a study) keep the name of their file.
std::string page_message(const io::InputProblem& p);

// {"error": "<first problem>", "problems": [{"path", "message"}, …]}, messages as page_message() writes them.
nlohmann::json problems_json(const io::InputError& e);

}  // namespace labrador::server
