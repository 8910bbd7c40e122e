#include "server/server.hpp"

#include <algorithm>
#include <charconv>
#include <deque>
#include <mutex>
#include <regex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "io/json_document.hpp"
#include "io/param_reference.hpp"
#include "io/results.hpp"
#include "io/scenario_library.hpp"
#include "io/toml_document.hpp"
#include "server/access.hpp"
#include "server/http_server.hpp"
#include "server/run_json.hpp"
#include "server/scenario_request.hpp"
#include "server/web_assets.hpp"
#include "server/when_job_finished.hpp"
#include "simulation/mean_value_estimate.hpp"

namespace labrador::server {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// A sweep: one run per value of one key (docs/workbench.md).
struct Sweep {
  std::string id;
  std::string key;
  std::vector<json> values;
  std::vector<std::string> runs;  // ids, one per value
};

constexpr const char* f64_type = "application/octet-stream";

HttpResponse body_response(std::string body, std::string_view type, int status = 200) {
  HttpResponse r;
  r.status = status;
  r.content_type = type;
  r.body = std::move(body);
  return r;
}

HttpResponse streamed(Pieces pieces, std::string_view type) {
  HttpResponse r;
  r.content_type = type;
  r.stream = std::move(pieces);
  return r;
}

HttpResponse json_response(const json& j, int status = 200) {
  return body_response(j.dump(-1, ' ', false, json::error_handler_t::replace), "application/json; charset=utf-8",
                       status);
}

const char* series_type(SeriesFormat f) {
  return f == SeriesFormat::f64 ? f64_type : "application/json; charset=utf-8";
}

SeriesFormat format_of(const HttpRequest& req) { return series_format(req.target.param("format").value_or("")); }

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
std::chrono::milliseconds wait_of(const HttpRequest& req, std::chrono::milliseconds cap) {
  const std::optional<std::string> text = req.target.param("wait");
  if (!text) return std::chrono::milliseconds{0};
  long ms = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), ms);
  if (ec != std::errc() || end != text->data() + text->size() || ms < 0) {
    throw RequestError(400, "wait: expected a whole number of milliseconds, got \"" + *text + "\"");
  }
  return std::min(std::chrono::milliseconds{ms}, cap);
}

// An answer once every run of `runs` has finished, or at the end of `wait`.
Deferred when_finished(std::vector<std::shared_ptr<Run>> runs, std::chrono::milliseconds wait,
                       std::function<HttpResponse()> answer) {
  Deferred d;
  d.until = Clock::now() + wait;
  d.ready = [runs] { return std::all_of(runs.begin(), runs.end(), [](const auto& r) { return r->finished(); }); };
  d.watch = [runs](const std::shared_ptr<void>& owner, const std::function<void()>& wake) {
    for (const std::shared_ptr<Run>& r : runs) r->on_finish(owner, wake);
  };
  d.answer = std::move(answer);
  return d;
}

// One route: a method and a path pattern, whose groups the handler reads.
struct Route {
  std::string method;
  std::regex pattern;
  std::function<HttpReply(const HttpRequest&, const std::smatch&)> handler;
};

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
  AccessPolicy access;
  std::string schema;
  std::mutex sweeps_mutex;
  std::deque<Sweep> sweeps;  // oldest first
  std::size_t next_sweep = 1;
  std::vector<Route> table;
  HttpServer http{options.http, [this](const HttpRequest& req) { return handle(req); }};
  // After the transport, so destroyed before it: its jobs are stopped and
  // their threads joined first, as the store's runs are.
  CompareJobs compares{options.compare, options.limits.threads};
  // Last, so destroyed first: its runs are cancelled and its threads joined
  // before the transport goes, whose waiting requests they would wake.
  RunStore store;

  // Every request: the access checks (server/access.hpp), then its route,
  // with the API's errors (docs/workbench.md) made answers.
  HttpReply handle(const HttpRequest& req) {
    RequestHead head{req.method,
                     req.target.path,
                     req.header("Host"),
                     req.header("Origin"),
                     req.header("Content-Type"),
                     req.header("Cookie"),
                     req.header("Authorization"),
                     req.target.param("token")};
    if (const std::optional<AccessRefusal> r = refusal(access, head)) return error_response(r->status, r->message);
    bool path_known = false;
    for (const Route& route : table) {
      std::smatch match;
      if (!std::regex_match(req.target.path, match, route.pattern)) continue;
      path_known = true;
      if (route.method != req.method) continue;
      try {
        return route.handler(req, match);
      } catch (const io::InputError& e) {
        return json_response(problems_json(e), 422);
      }
    }
    if (path_known) return error_response(405, "method " + req.method + " is not allowed on " + req.target.path);
    return error_response(404, "no such resource: " + req.target.path);
  }

  template <class F>
  void route(std::string method, const char* pattern, F f) {
    table.push_back({std::move(method), std::regex(pattern), std::move(f)});
  }

  std::shared_ptr<Run> run_of(const std::string& id) const {
    std::shared_ptr<Run> run = store.find(id);
    if (!run) throw RequestError(404, "no run " + id + " (never started, deleted, or forgotten as the oldest)");
    return run;
  }

  // Queues the runs, or throws why not: 429 when waiting clears it (the
  // queue drains, runs finish and are forgotten), 413 when it never would.
  std::vector<std::shared_ptr<Run>> submit(std::vector<io::LoadedScenario> scenarios, const std::string& label) {
    Refusal why;
    std::vector<std::shared_ptr<Run>> runs = store.submit(std::move(scenarios), label, &why);
    if (runs.empty()) {
      if (why.clears) throw RequestError(429, why.message + "; try again when a run has finished");
      throw RequestError(413, why.message);
    }
    return runs;
  }

  std::shared_ptr<CompareJob> compare_of(const std::string& id) const {
    std::shared_ptr<CompareJob> job = compares.find(id);
    if (!job) throw RequestError(404, "no compare " + id + " (never started, or forgotten as the oldest)");
    return job;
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
    route("GET", "/", [this](const HttpRequest& req, const std::smatch&) -> HttpReply {
      const std::optional<std::string_view> page = find_web_file("index.html");
      HttpResponse r = body_response(std::string(page.value_or(placeholder_page)), "text/html; charset=utf-8");
      // The page's first load, from the address printed at start-up: its
      // requests carry the token from now on (server/access.hpp).
      if (!options.token.empty() && req.target.param("token") == options.token) {
        r.headers.emplace_back(
            "Set-Cookie", token_cookie_name(access.port) + "=" + options.token + "; Path=/; HttpOnly; SameSite=Strict");
      }
      return r;
    });
    route("GET", "/assets/(.+)", [](const HttpRequest&, const std::smatch& m) -> HttpReply {
      const std::string path = m[1].str();
      const std::optional<std::string_view> file = find_web_file(path);
      if (!file) throw RequestError(404, "no asset " + path);
      return body_response(std::string(*file), content_type(path));
    });

    route("GET", "/api/version", [this](const HttpRequest&, const std::smatch&) -> HttpReply {
      return json_response({{"version", options.version}});
    });
    route("GET", "/api/schema", [this](const HttpRequest&, const std::smatch&) -> HttpReply {
      return body_response(schema, "application/json; charset=utf-8");
    });
    route("GET", "/api/library", [](const HttpRequest&, const std::smatch&) -> HttpReply {
      json list = json::array();
      for (const io::LibraryEntry& e : io::library_entries()) {
        list.push_back({{"name", e.name}, {"kind", library_kind_name(e.kind)}, {"title", e.title}});
      }
      return json_response(list);
    });
    route("GET", "/api/library/(.+)", [](const HttpRequest&, const std::smatch& m) -> HttpReply {
      const io::LibraryEntry* e = io::find_library_entry(m[1].str());
      if (e == nullptr) throw RequestError(404, "no library entry " + m[1].str() + " (GET /api/library lists them)");
      const io::Node document = io::parse_toml_document(e->text, "scenarios/" + std::string(e->path));
      return json_response({{"name", e->name}, {"toml", e->text}, {"scenario", json::parse(io::json_text(document))}});
    });

    route("POST", "/api/check", [this](const HttpRequest& req, const std::smatch&) -> HttpReply {
      const io::Node document = scenario_document(parse_body(req.body));
      const io::LoadedScenario loaded = checked(document);
      json warnings = json::array();
      for (const io::InputProblem& w : loaded.warnings)
        warnings.push_back({{"key", w.key}, {"message", page_message(w)}});
      json signals = json::array();
      for (const Column& c : loaded.model.outputs) {
        signals.push_back({{"name", c.name}, {"unit", c.signal->unit}, {"meaning", c.signal->meaning}});
      }
      return json_response({{"ok", true},
                            {"scenario", json::parse(io::json_text(document))},
                            {"resolved", json::parse(io::resolved_scenario_json(loaded.scenario))},
                            {"warnings", std::move(warnings)},
                            {"signals", std::move(signals)}});
    });

    route("POST", "/api/runs", [this](const HttpRequest& req, const std::smatch&) -> HttpReply {
      const json body = parse_body(req.body);
      // ?wait=MS: answer as GET /api/runs/<id>?wait=MS does, so that a short
      // run needs no second request (read first: a bad one starts nothing).
      const std::chrono::milliseconds wait = wait_of(req, options.max_wait);
      std::vector<io::LoadedScenario> one;
      one.push_back(checked(scenario_document(body)));
      std::vector<std::shared_ptr<Run>> runs = submit(std::move(one), label_of(body));
      const std::shared_ptr<Run> run = runs.front();
      if (!req.target.param("wait")) return json_response({{"id", run->id}}, 202);
      return when_finished(std::move(runs), wait,
                           [run] { return json_response(run_json(*run), run->finished() ? 200 : 202); });
    });
    route("GET", "/api/runs/([^/]+)", [this](const HttpRequest& req, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<Run> run = run_of(m[1].str());
      return when_finished({run}, wait_of(req, options.max_wait), [run] { return json_response(run_json(*run)); });
    });
    route("GET", "/api/runs/([^/]+)/model-spread", [this](const HttpRequest& req, const std::smatch& m) -> HttpReply {
      return get_model_spread(req, run_of(m[1].str()));
    });
    route("GET", "/api/runs/([^/]+)/signals", [this](const HttpRequest& req, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<Run> run = run_of(m[1].str());
      const std::optional<std::string> names = req.target.param("names");
      if (!names) throw RequestError(400, "names: give the signals to send, e.g. ?names=speed,ws*.creepage");
      const SeriesFormat format = format_of(req);
      return streamed(signals_body(run, *names, format), series_type(format));
    });
    route("GET", "/api/runs/([^/]+)/events", [this](const HttpRequest& req, const std::smatch& m) -> HttpReply {
      const SeriesFormat format = format_of(req);
      return streamed(events_body(run_of(m[1].str()), format), series_type(format));
    });
    route("POST", "/api/runs/([^/]+)/cancel", [this](const HttpRequest&, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<Run> run = run_of(m[1].str());
      run->cancel();
      // A running run stops at its next step: wait a little so the answer says so.
      Deferred d = when_finished({run}, std::chrono::milliseconds{2000}, [run] {
        return json_response({{"id", run->id}, {"status", run_status_name(run->snapshot().status)}});
      });
      d.courtesy = true;
      return d;
    });
    route("DELETE", "/api/runs/([^/]+)", [this](const HttpRequest&, const std::smatch& m) -> HttpReply {
      if (!store.remove(m[1].str())) throw RequestError(404, "no run " + m[1].str());
      return json_response({{"id", m[1].str()}, {"deleted", true}});
    });
    route("GET", "/api/runs/([^/]+)/files/(.+)", [this](const HttpRequest&, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<Run> run = run_of(m[1].str());
      const std::string name = m[2].str();
      std::optional<Pieces> file = download(run, name, options.results);
      if (!file) {
        throw RequestError(404, "no file " + name +
                                    "; a run's files are scenario.toml, scenario.json, timeseries.csv, "
                                    "timeseries.h5, summary.json and events.csv");
      }
      HttpResponse r = streamed(std::move(*file), content_type(name));
      r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + run->id + "-" + name + "\"");
      return r;
    });

    route("POST", "/api/sweeps",
          [this](const HttpRequest& req, const std::smatch&) -> HttpReply { return post_sweep(req); });
    route("GET", "/api/sweeps/([^/]+)",
          [this](const HttpRequest& req, const std::smatch& m) -> HttpReply { return get_sweep(req, m[1].str()); });

    route("POST", "/api/compares", [this](const HttpRequest& req, const std::smatch&) -> HttpReply {
      std::shared_ptr<CompareJob> job =
          compares.submit(compare_request(parse_body(req.body), options.compare, options.budget));
      if (!job) throw RequestError(429, "a compare study is running already; try again when it has finished");
      return json_response({{"id", job->id}}, 202);
    });
    route("GET", "/api/compares/([^/]+)", [this](const HttpRequest& req, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<CompareJob> job = compare_of(m[1].str());
      return when_compare_finished(job, wait_of(req, options.max_wait),
                                   [job] { return json_response(job->answer_json()); });
    });
    route("POST", "/api/compares/([^/]+)/cancel", [this](const HttpRequest&, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<CompareJob> job = compare_of(m[1].str());
      compares.cancel(job->id);
      // Its runs in flight stop at their next step: wait a little so the answer says so.
      Deferred d = when_compare_finished(job, std::chrono::milliseconds{2000}, [job] {
        return json_response({{"id", job->id}, {"status", compare_status_name(job->snapshot().status)}});
      });
      d.courtesy = true;
      return d;
    });
    route("GET", "/api/compares/([^/]+)/files/(.+)", [this](const HttpRequest&, const std::smatch& m) -> HttpReply {
      const std::shared_ptr<CompareJob> job = compare_of(m[1].str());
      std::optional<Pieces> file = compare_download(job, m[2].str());
      if (!file)
        throw RequestError(404, "no file " + m[2].str() +
                                    "; a compare's files are report.html, comparison.csv, verdict.txt and runs.csv");
      HttpResponse r = streamed(std::move(*file), content_type(m[2].str()));
      r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + job->id + "-" + m[2].str() + "\"");
      return r;
    });
  }

  // The run's stopping distance under the other model choices, computed on
  // the first request (server/model_spread_job.hpp); ?wait=MS as for a run.
  HttpReply get_model_spread(const HttpRequest& req, const std::shared_ptr<Run>& run) {
    const std::chrono::milliseconds wait = wait_of(req, options.max_wait);
    const RunStatus status = run->snapshot().status;
    if (status != RunStatus::done) {
      throw RequestError(409, "run " + run->id + " is " + std::string(run_status_name(status)) +
                                  ": a model spread needs a run that is done");
    }
    Refusal why;
    const std::shared_ptr<ModelSpreadJob> job = store.model_spread(run, &why);
    if (!job) throw RequestError(why.clears ? 429 : 503, why.message);
    return when_job_finished(job, wait, [job, id = run->id] {
      json j = job->answer_json();
      j["id"] = id;
      return json_response(j, job->finished() ? 200 : 202);
    });
  }

  HttpReply post_sweep(const HttpRequest& req) {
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
          // Named by the value already where the value itself is wrong.
          if (p.file != where) p.problem = where + " = " + value.dump() + (p.problem.empty() ? "" : ": " + p.problem);
          problems.push_back(std::move(p));
        }
      }
      sweep.values.push_back(value);
    }
    if (!problems.empty()) throw io::InputError(problems);
    const std::vector<std::shared_ptr<Run>> runs = submit(std::move(scenarios), label_of(body));
    for (const std::shared_ptr<Run>& r : runs) sweep.runs.push_back(r->id);
    {
      const std::lock_guard lock(sweeps_mutex);
      sweep.id = "s" + std::to_string(next_sweep++);
      sweeps.push_back(sweep);
      if (sweeps.size() > options.max_sweeps) sweeps.pop_front();
    }
    return json_response({{"id", sweep.id}}, 202);
  }

  HttpReply get_sweep(const HttpRequest& req, const std::string& id) {
    Sweep sweep;
    {
      const std::lock_guard lock(sweeps_mutex);
      const auto it = std::find_if(sweeps.begin(), sweeps.end(), [&](const Sweep& s) { return s.id == id; });
      if (it == sweeps.end()) throw RequestError(404, "no sweep " + id);
      sweep = *it;
    }
    std::vector<std::shared_ptr<Run>> runs;  // null: forgotten
    for (const std::string& run_id : sweep.runs) runs.push_back(store.find(run_id));
    std::vector<std::shared_ptr<Run>> kept;
    std::copy_if(runs.begin(), runs.end(), std::back_inserter(kept), [](const auto& r) { return r != nullptr; });
    return when_finished(std::move(kept), wait_of(req, options.max_wait),
                         [sweep = std::move(sweep), runs = std::move(runs)] { return sweep_json(sweep, runs); });
  }

  static HttpResponse sweep_json(const Sweep& sweep, const std::vector<std::shared_ptr<Run>>& runs) {
    json entries = json::array();
    bool all_finished = true;
    bool any_started = false;
    for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
      const std::shared_ptr<Run>& run = runs[i];
      json entry = {{"value", sweep.values[i]}, {"run", sweep.runs[i]}, {"summary", nullptr}};
      if (!run) {
        entry["status"] = "forgotten";
        entries.push_back(std::move(entry));
        continue;
      }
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
      entries.push_back(std::move(entry));
    }
    const char* status = all_finished ? "done" : any_started ? "running" : "queued";
    return json_response({{"id", sweep.id}, {"key", sweep.key}, {"status", status}, {"runs", std::move(entries)}});
  }
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Server::~Server() = default;

int Server::bind() {
  const ServerOptions& o = impl_->options;
  const int port = impl_->http.bind(o.host, o.port);
  AccessPolicy& a = impl_->access;
  a.port = port;
  a.hosts = o.allowed_hosts;
  a.ip_literals = !is_loopback(o.host);
  a.token = o.token;
  return port;
}

void Server::listen() { impl_->http.run(); }

void Server::stop() { impl_->http.stop(); }

}  // namespace labrador::server
