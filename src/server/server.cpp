#include "server/server.hpp"

#include <httplib.h>

#include <algorithm>
#include <charconv>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "io/json_document.hpp"
#include "io/param_reference.hpp"
#include "io/results.hpp"
#include "io/scenario_library.hpp"
#include "io/toml_document.hpp"
#include "server/run_json.hpp"
#include "server/scenario_request.hpp"
#include "server/web_assets.hpp"
#include "simulation/mean_value_estimate.hpp"

namespace labrador::server {
namespace {

using nlohmann::json;

// A sweep: one run per value of one key (docs/workbench.md).
struct Sweep {
  std::string id;
  std::string key;
  std::vector<json> values;
  std::vector<std::string> runs;  // ids, one per value
};

constexpr const char* json_type = "application/json; charset=utf-8";
constexpr const char* f64_type = "application/octet-stream";

// Every answer goes out as it is: httplib compresses a set_content body of a
// text type, with Brotli for a browser, at about 3 ms per kB here (uPlot took
// 0.65 s, a 12-car run's answers seconds), to save bytes on what is mostly a
// loopback connection. A content provider of known length it sends unchanged.
void send_body(httplib::Response& res, std::string body, std::string_view type) {
  auto shared = std::make_shared<const std::string>(std::move(body));
  res.set_content_provider(shared->size(), std::string(type),
                           [shared](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             return sink.write(shared->data() + offset, length);
                           });
}

void send_json(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  // An error (short) as a body, which tells the error handler below to keep it.
  if (status >= 400) {
    res.set_content(j.dump(), json_type);
  } else {
    send_body(res, j.dump(), json_type);
  }
}

const char* series_type(SeriesFormat f) { return f == SeriesFormat::f64 ? f64_type : json_type; }

SeriesFormat format_of(const httplib::Request& req) {
  return series_format(req.has_param("format") ? req.get_param_value("format") : "");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, {{"error", message}}, status);
}

std::string_view library_kind_name(io::LibraryKind k) {
  switch (k) {
    case io::LibraryKind::preset:
      return "preset";
    case io::LibraryKind::scenario:
      return "scenario";
    case io::LibraryKind::validation:
      return "validation";
    case io::LibraryKind::benchmark:
      return "benchmark";
    case io::LibraryKind::study:
      return "study";
  }
  return "scenario";
}

// ?wait=MS as a duration, capped; 0 when absent.
std::chrono::milliseconds wait_of(const httplib::Request& req, std::chrono::milliseconds cap) {
  if (!req.has_param("wait")) return std::chrono::milliseconds{0};
  const std::string text = req.get_param_value("wait");
  long ms = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), ms);
  if (ec != std::errc() || end != text.data() + text.size() || ms < 0) {
    throw RequestError(400, "wait: expected a whole number of milliseconds, got \"" + text + "\"");
  }
  return std::min(std::chrono::milliseconds{ms}, cap);
}

}  // namespace

bool is_loopback(std::string_view host) noexcept {
  return host == "localhost" || host == "::1" || host.starts_with("127.");
}

struct Server::Impl {
  explicit Impl(ServerOptions o) : options(std::move(o)), store(options.limits) {
    schema = json{{"fields", json::parse(io::parameter_reference_json())}}.dump();
    std::filesystem::create_directories(options.results);
    routes();
  }

  ServerOptions options;
  RunStore store;
  std::string schema;
  httplib::Server http;
  std::mutex sweeps_mutex;
  std::deque<Sweep> sweeps;  // oldest first
  std::size_t next_sweep = 1;

  // The handler `f`, with the API's errors (docs/workbench.md) made responses.
  template <class F>
  httplib::Server::Handler api(F f) {
    return [f = std::move(f)](const httplib::Request& req, httplib::Response& res) {
      try {
        f(req, res);
      } catch (const RequestError& e) {
        send_error(res, e.status(), e.what());
      } catch (const io::InputError& e) {
        send_json(res, problems_json(e), 422);
      } catch (const std::exception& e) {
        send_error(res, 500, std::string("internal error: ") + e.what());
      }
    };
  }

  std::shared_ptr<Run> run_of(const httplib::Request& req) const {
    std::shared_ptr<Run> run = store.find(req.matches[1].str());
    if (!run)
      throw RequestError(404,
                         "no run " + req.matches[1].str() + " (never started, deleted, or forgotten as the oldest)");
    return run;
  }

  // The scenario of a request, within the server's budget.
  io::LoadedScenario checked(const io::Node& document, const std::vector<io::Assignment>& edits = {}) const {
    io::LoadedScenario loaded = load_request(document, edits);
    check_run_budget(loaded.model, options.budget);
    return loaded;
  }

  static std::string label_of(const json& body) {
    if (!body.contains("label")) return "";
    if (!body["label"].is_string()) throw RequestError(400, "label: expected a string");
    return body["label"].get<std::string>();
  }

  void routes() {
    // SO_REUSEADDR alone: httplib's default, SO_REUSEPORT, would let a second
    // server bind the same port and share its connections, without an error.
    http.set_socket_options([](socket_t sock) {
      const int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    http.set_payload_max_length(options.max_body_bytes);
    // A status without a body (httplib's own 404, 413, 400): the API's error shape.
    http.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return;
      if (res.status == 413) {
        send_error(res, 413,
                   "the request body is larger than the limit of " + std::to_string(options.max_body_bytes) + " bytes");
      } else if (res.status == 404) {
        send_error(res, 404, "no such resource: " + req.path);
      } else {
        send_error(res, res.status, "the request could not be served (HTTP " + std::to_string(res.status) + ")");
      }
    });

    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      const std::optional<std::string_view> page = find_web_file("index.html");
      send_body(res, std::string(page.value_or(placeholder_page)), "text/html; charset=utf-8");
    });
    http.Get("/assets/(.+)", api([](const httplib::Request& req, httplib::Response& res) {
               const std::string path = req.matches[1].str();
               const std::optional<std::string_view> file = find_web_file(path);
               if (!file) throw RequestError(404, "no asset " + path);
               send_body(res, std::string(*file), content_type(path));
             }));

    http.Get("/api/version", api([this](const httplib::Request&, httplib::Response& res) {
               send_json(res, {{"version", options.version}});
             }));
    http.Get("/api/schema",
             [this](const httplib::Request&, httplib::Response& res) { send_body(res, schema, json_type); });
    http.Get("/api/library", api([](const httplib::Request&, httplib::Response& res) {
               json list = json::array();
               for (const io::LibraryEntry& e : io::library_entries()) {
                 list.push_back({{"name", e.name}, {"kind", library_kind_name(e.kind)}, {"title", e.title}});
               }
               send_json(res, list);
             }));
    http.Get(
        "/api/library/(.+)", api([](const httplib::Request& req, httplib::Response& res) {
          const io::LibraryEntry* e = io::find_library_entry(req.matches[1].str());
          if (e == nullptr)
            throw RequestError(404, "no library entry " + req.matches[1].str() + " (GET /api/library lists them)");
          const io::Node document = io::parse_toml_document(e->text, "scenarios/" + std::string(e->path));
          send_json(res, {{"name", e->name}, {"toml", e->text}, {"scenario", json::parse(io::json_text(document))}});
        }));

    http.Post("/api/check", api([this](const httplib::Request& req, httplib::Response& res) {
                const io::Node document = scenario_document(parse_body(req.body));
                const io::LoadedScenario loaded = checked(document);
                json warnings = json::array();
                for (const WarningSummary& w : io::warning_summaries(loaded)) {
                  warnings.push_back({{"key", w.key}, {"message", w.message}});
                }
                json signals = json::array();
                for (const Column& c : loaded.model.outputs) {
                  signals.push_back({{"name", c.name}, {"unit", c.signal->unit}, {"meaning", c.signal->meaning}});
                }
                send_json(res, {{"ok", true},
                                {"scenario", json::parse(io::json_text(document))},
                                {"resolved", json::parse(io::resolved_scenario_json(loaded.scenario))},
                                {"warnings", std::move(warnings)},
                                {"signals", std::move(signals)}});
              }));

    http.Post("/api/runs", api([this](const httplib::Request& req, httplib::Response& res) {
                const json body = parse_body(req.body);
                // ?wait=MS: answer as GET /api/runs/<id>?wait=MS does, so that a
                // short run needs no second request (read first: a bad one starts nothing).
                const std::chrono::milliseconds wait = wait_of(req, options.max_wait);
                std::vector<io::LoadedScenario> one;
                one.push_back(checked(scenario_document(body)));
                const std::vector<std::shared_ptr<Run>> runs = store.submit(std::move(one), label_of(body));
                if (runs.empty()) throw RequestError(429, "the run queue is full; try again when a run has finished");
                if (!req.has_param("wait")) {
                  send_json(res, {{"id", runs.front()->id}}, 202);
                  return;
                }
                runs.front()->wait(wait);
                send_json(res, run_json(*runs.front()), runs.front()->finished() ? 200 : 202);
              }));
    http.Get("/api/runs/([^/]+)", api([this](const httplib::Request& req, httplib::Response& res) {
               const std::shared_ptr<Run> run = run_of(req);
               run->wait(wait_of(req, options.max_wait));
               send_json(res, run_json(*run));
             }));
    http.Get("/api/runs/([^/]+)/signals", api([this](const httplib::Request& req, httplib::Response& res) {
               const std::shared_ptr<Run> run = run_of(req);
               if (!req.has_param("names"))
                 throw RequestError(400, "names: give the signals to send, e.g. ?names=speed,ws*.creepage");
               const SeriesFormat format = format_of(req);
               send_body(res, signals_body(*run, req.get_param_value("names"), format), series_type(format));
             }));
    http.Get("/api/runs/([^/]+)/events", api([this](const httplib::Request& req, httplib::Response& res) {
               const SeriesFormat format = format_of(req);
               send_body(res, events_body(*run_of(req), format), series_type(format));
             }));
    http.Post("/api/runs/([^/]+)/cancel", api([this](const httplib::Request& req, httplib::Response& res) {
                const std::shared_ptr<Run> run = run_of(req);
                run->cancel();
                // A running run stops at its next step: wait a little so the answer says so.
                run->wait(std::chrono::milliseconds{2000});
                send_json(res, {{"id", run->id}, {"status", run_status_name(run->snapshot().status)}});
              }));
    http.Delete("/api/runs/([^/]+)", api([this](const httplib::Request& req, httplib::Response& res) {
                  if (!store.remove(req.matches[1].str())) throw RequestError(404, "no run " + req.matches[1].str());
                  send_json(res, {{"id", req.matches[1].str()}, {"deleted", true}});
                }));
    http.Get("/api/runs/([^/]+)/files/(.+)", api([this](const httplib::Request& req, httplib::Response& res) {
               const std::shared_ptr<Run> run = run_of(req);
               const std::string name = req.matches[2].str();
               const std::optional<std::string> file = download(*run, name, options.results);
               if (!file) {
                 throw RequestError(404, "no file " + name +
                                             "; a run's files are scenario.toml, scenario.json, timeseries.csv, "
                                             "timeseries.h5, summary.json and events.csv");
               }
               res.set_header("Content-Disposition", "attachment; filename=\"" + run->id + "-" + name + "\"");
               send_body(res, *file, content_type(name));
             }));

    http.Post("/api/sweeps",
              api([this](const httplib::Request& req, httplib::Response& res) { post_sweep(req, res); }));
    http.Get("/api/sweeps/([^/]+)",
             api([this](const httplib::Request& req, httplib::Response& res) { get_sweep(req, res); }));
  }

  void post_sweep(const httplib::Request& req, httplib::Response& res) {
    const json body = parse_body(req.body);
    const io::Node document = scenario_document(body);
    if (!body.contains("key") || !body["key"].is_string() || body["key"].get<std::string>().empty()) {
      throw RequestError(400, "key: expected the dotted key to vary, e.g. \"environment.adhesion[0].mu0\"");
    }
    if (!body.contains("values") || !body["values"].is_array() || body["values"].empty()) {
      throw RequestError(400, "values: expected a non-empty list of values for the key");
    }
    if (body["values"].size() > options.max_sweep_values) {
      throw RequestError(413, "values: at most " + std::to_string(options.max_sweep_values) + " values in one sweep");
    }
    Sweep sweep;
    sweep.key = body["key"].get<std::string>();
    std::vector<io::LoadedScenario> scenarios;
    std::vector<io::InputProblem> problems;
    for (std::size_t i = 0; i < body["values"].size(); ++i) {
      const json& value = body["values"][i];
      const std::string where = "values[" + std::to_string(i) + "]";
      try {
        // As `--set KEY=VALUE` does (io/document_edit.hpp).
        scenarios.push_back(checked(document, {{sweep.key, value_node(value, where)}}));
      } catch (const io::InputError& e) {
        for (io::InputProblem p : e.problems()) {
          p.problem = where + " = " + value.dump() + (p.problem.empty() ? "" : ": " + p.problem);
          problems.push_back(std::move(p));
        }
      }
      sweep.values.push_back(value);
    }
    if (!problems.empty()) throw io::InputError(problems);
    const std::vector<std::shared_ptr<Run>> runs = store.submit(std::move(scenarios), label_of(body));
    if (runs.empty())
      throw RequestError(429, "the run queue cannot take " + std::to_string(sweep.values.size()) + " more runs now");
    for (const std::shared_ptr<Run>& r : runs) sweep.runs.push_back(r->id);
    {
      const std::lock_guard lock(sweeps_mutex);
      sweep.id = "s" + std::to_string(next_sweep++);
      sweeps.push_back(sweep);
      if (sweeps.size() > options.max_sweeps) sweeps.pop_front();
    }
    send_json(res, {{"id", sweep.id}}, 202);
  }

  void get_sweep(const httplib::Request& req, httplib::Response& res) {
    Sweep sweep;
    {
      const std::lock_guard lock(sweeps_mutex);
      const auto it =
          std::find_if(sweeps.begin(), sweeps.end(), [&](const Sweep& s) { return s.id == req.matches[1].str(); });
      if (it == sweeps.end()) throw RequestError(404, "no sweep " + req.matches[1].str());
      sweep = *it;
    }
    const auto deadline = std::chrono::steady_clock::now() + wait_of(req, options.max_wait);
    json runs = json::array();
    bool all_finished = true;
    bool any_started = false;
    for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
      const std::shared_ptr<Run> run = store.find(sweep.runs[i]);
      json entry = {{"value", sweep.values[i]}, {"run", sweep.runs[i]}, {"summary", nullptr}};
      if (!run) {
        entry["status"] = "forgotten";
        runs.push_back(std::move(entry));
        continue;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      run->wait(std::max(left, std::chrono::milliseconds{0}));
      const Run::Snapshot s = run->snapshot();
      entry["status"] = run_status_name(s.status);
      if (run->finished()) {
        entry["summary"] = io::summary_document(run->loaded, *run->summary);
        // The paper's Fig. 9 sets it beside the simulated stop.
        const MeanValueEstimate en = en14531_mean_value(run->loaded.scenario, run->loaded.model);
        if (en.deceleration > 0.0) entry["en14531_m"] = en.stopping_distance;
      } else {
        all_finished = false;
      }
      any_started = any_started || s.status != RunStatus::queued;
      runs.push_back(std::move(entry));
    }
    const char* status = all_finished ? "done" : any_started ? "running" : "queued";
    send_json(res, {{"id", sweep.id}, {"key", sweep.key}, {"status", status}, {"runs", std::move(runs)}});
  }
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Server::~Server() = default;

int Server::bind() {
  const ServerOptions& o = impl_->options;
  // Enough HTTP threads for a page's parallel requests and its long polls.
  impl_->http.new_task_queue = [] { return new httplib::ThreadPool(16); };
  const int port =
      o.port == 0 ? impl_->http.bind_to_any_port(o.host) : (impl_->http.bind_to_port(o.host, o.port) ? o.port : -1);
  if (port < 0)
    throw std::runtime_error("cannot listen on " + o.host + ":" + std::to_string(o.port) +
                             " (in use, or not an address of this machine)");
  return port;
}

void Server::listen() { impl_->http.listen_after_bind(); }

void Server::stop() { impl_->http.stop(); }

}  // namespace labrador::server
