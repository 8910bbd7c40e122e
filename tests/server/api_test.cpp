// The API of docs/workbench.md against a server in this process: schema,
// library, check, runs (same result as `labrador run`), signals, downloads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <vector>

#include "io/param_reference.hpp"
#include "io/scenario_loader.hpp"
#include "server/server_support.hpp"
#include "server/web_assets.hpp"
#include "simulation/run.hpp"

namespace labrador::server_test {
namespace {

TEST_F(ServerTest, SchemaListsEveryParameterWithChoicesAndGroup) {
  start();
  const Reply r = get("/api/schema");
  ASSERT_EQ(r.status, 200);
  const json fields = r.body_json().at("fields");
  const std::vector<io::ParamRow> rows = io::parameter_reference();
  ASSERT_EQ(fields.size(), rows.size());
  const std::set<std::string> groups = {"train", "vehicle", "wheelset", "wsp", "sander", "environment", "simulation"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& f = fields[i];
    EXPECT_EQ(f.at("key"), rows[i].path);
    for (const char* member : {"kind", "unit", "default", "meaning", "source", "group"}) {
      EXPECT_TRUE(f.contains(member)) << rows[i].path << " lacks " << member;
    }
    EXPECT_TRUE(groups.contains(f.at("group").get<std::string>())) << rows[i].path << ": " << f.at("group");
    if (rows[i].kind == "choice") {
      ASSERT_TRUE(f.contains("choices")) << rows[i].path;
      EXPECT_FALSE(f.at("choices").empty()) << rows[i].path;
    }
  }
  // Spot checks against the model's own enums and the paper's panels.
  const auto field = [&](const std::string& key) {
    return *std::find_if(fields.begin(), fields.end(), [&](const json& f) { return f.at("key") == key; });
  };
  EXPECT_EQ(field("simulation.format").at("choices"), json({"csv", "hdf5"}));
  EXPECT_EQ(field("train.vehicles[].wsp.release_slide").at("group"), "wsp");
  EXPECT_EQ(field("train.vehicles[].sander.rate").at("group"), "sander");
  EXPECT_EQ(field("train.vehicles[].wheelset.wheel.radius").at("group"), "wheelset");
  EXPECT_EQ(field("train.vehicles[].mass").at("group"), "vehicle");
  EXPECT_EQ(field("environment.initial_speed").at("group"), "environment");
  const json presets = field("train.preset").at("choices");
  EXPECT_NE(std::find(presets.begin(), presets.end(), "class158-tare"), presets.end());
}

TEST_F(ServerTest, LibraryListsAndSendsEntries) {
  start();
  const json list = get("/api/library").body_json();
  ASSERT_FALSE(list.empty());
  bool found = false;
  for (const json& e : list) found = found || (e.at("name") == "class158-leaf-patch" && e.at("kind") == "scenario");
  EXPECT_TRUE(found) << list.dump();
  const Reply r = get("/api/library/class158-leaf-patch");
  ASSERT_EQ(r.status, 200) << r.body;
  const json entry = r.body_json();
  EXPECT_NE(entry.at("toml").get<std::string>().find("[train]"), std::string::npos);
  // Its JSON form loads to the same model as its TOML.
  const io::LoadedScenario from_toml = io::load_scenario_text(entry.at("toml").get<std::string>(), "a");
  const io::LoadedScenario from_json = io::load_scenario_json(entry.at("scenario").dump(), "b");
  EXPECT_TRUE(from_toml.model == from_json.model);
  EXPECT_EQ(get("/api/library/no-such-thing").status, 404);
}

TEST_F(ServerTest, CheckResolvesAScenarioAndListsItsSignals) {
  start();
  const Reply r = post("/api/check", json{{"scenario", class158}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.body_json();
  EXPECT_EQ(j.at("ok"), true);
  EXPECT_DOUBLE_EQ(j.at("resolved").at("environment").at("initial_speed").get<double>(), 75 * 0.44704);
  EXPECT_EQ(j.at("resolved").at("train").at("vehicles").size(), 2u);
  const json& signals = j.at("signals");
  EXPECT_TRUE(
      std::any_of(signals.begin(), signals.end(), [](const json& s) { return s.at("name") == "ws8.creepage"; }));
  EXPECT_EQ(post("/api/check", json{{"toml", "[train]\npreset = \"class158-tare\"\n"}}).status, 200);
}

TEST_F(ServerTest, CheckGivesTheScenarioAsWrittenAndItsWarnings) {
  start();
  // A bare number above the train's top speed: a warning, as `labrador check` prints.
  const Reply r = post("/api/check", json{{"toml",
                                           "[train]\npreset = \"class158-tare\"\n"
                                           "[environment]\ninitial_speed = 75\n"}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.body_json();
  EXPECT_EQ(j.at("scenario").at("train").at("preset"), "class158-tare");  // not expanded
  EXPECT_FALSE(j.at("scenario").at("train").contains("vehicles"));
  ASSERT_EQ(j.at("warnings").size(), 1u) << r.body;
  EXPECT_EQ(j.at("warnings")[0].at("key"), "environment.initial_speed");
  EXPECT_EQ(post("/api/check", json{{"scenario", class158}}).body_json().at("warnings").size(), 0u);
}

// A run's summary lists the scenario's warnings, then the run's own: the
// GM/RT2461 one when the rear axles stop on too much sand, as summary.json.
TEST_F(ServerTest, ARunsSummaryKeepsTheScenariosWarningsAndAddsTheRearAxleOne) {
  start();
  const Reply r = post("/api/runs?wait=60000",
                       json{{"toml",
                             "[train]\npreset = \"class158-tare\"\n"
                             "all_vehicles.wsp = { enabled = true, release_time = \"2 ms\" }\n"
                             "all_vehicles.sander = { wheelsets = [], control = \"continuous\", rate = \"5 kg/min\" }\n"
                             "sanded_axles = [7]\n"
                             "[environment]\ninitial_speed = \"60 mph\"\nbrake_demand = { demand = \"notch 3\" }\n"
                             "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = 0.06\n"
                             "[simulation]\ntime_step = \"5 ms\"\n"}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json summary = r.body_json().at("summary");
  ASSERT_EQ(summary.at("warnings").size(), 2u) << summary.at("warnings").dump();
  EXPECT_EQ(summary.at("warnings")[0].at("key"), "simulation.time_step");
  EXPECT_EQ(summary.at("warnings")[1].at("key"), "sander");
  EXPECT_EQ(summary.at("warnings")[1].at("message"),
            "warning: " + summary.at("sanding").at("warning").get<std::string>());
}

TEST_F(ServerTest, CheckReportsProblemsWithTheirJsonPaths) {
  start();
  const json bad = {{"train", {{"vehicles", json::array({{{"mass", "38 t"}}, {{"mass", "-3 t"}}})}}}};
  const Reply r = post("/api/check", json{{"scenario", bad}});
  ASSERT_EQ(r.status, 422) << r.body;
  const json j = r.body_json();
  EXPECT_EQ(j.at("ok"), false);
  ASSERT_EQ(j.at("problems").size(), 1u) << r.body;
  EXPECT_EQ(j.at("problems")[0].at("path"), "train.vehicles[1].mass");
  EXPECT_NE(j.at("problems")[0].at("message").get<std::string>().find("-3 t"), std::string::npos) << r.body;
  EXPECT_EQ(j.at("error"), j.at("problems")[0].at("message"));
  // In plain words: the key first, not the server's name for the request.
  EXPECT_EQ(j.at("error").get<std::string>().rfind("'train.vehicles[1].mass' = \"-3 t\": ", 0), 0u) << r.body;
  // A TOML syntax error: 422 with where it is.
  const Reply t = post("/api/check", json{{"toml", "[train\n"}});
  EXPECT_EQ(t.status, 422) << t.body;
  EXPECT_EQ(t.body_json().at("error").get<std::string>().rfind("line 1, column ", 0), 0u) << t.body;
}

TEST_F(ServerTest, CheckGivesWarningsInPlainWords) {
  start();
  // 75 m/s (168 mph) for a 90 mph train: used as given, with a warning.
  const json fast = {{"train", {{"preset", "class158-tare"}}}, {"environment", {{"initial_speed", 75}}}};
  const Reply r = post("/api/check", json{{"scenario", fast}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json warnings = r.body_json().at("warnings");
  ASSERT_FALSE(warnings.empty()) << r.body;
  EXPECT_EQ(warnings[0].at("key"), "environment.initial_speed") << r.body;
  EXPECT_EQ(warnings[0].at("message").get<std::string>().rfind("'environment.initial_speed' = 75: ", 0), 0u) << r.body;
}

TEST_F(ServerTest, RunGivesTheStoppingDistanceOfLabradorRun) {
  start();
  const json status = run_to_end(class158);
  const fs::path file = scenario("class158.json", class158.dump());
  const cli_test::CommandResult cli = labrador("run -q -o out " + cli_test::quoted(file.string()));
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const json summary = json::parse(cli_test::read_text(work() / "out" / "summary.json"));
  const double served = status.at("summary").at("stopping_distance_m");
  const double ran = summary.at("stopping_distance_m");
  EXPECT_EQ(served, ran);  // to the last bit
  EXPECT_EQ(status.at("summary").at("wsp").at("cycles"), summary.at("wsp").at("cycles"));
  EXPECT_EQ(status.at("progress").at("fraction"), 1.0);
  // The events, as events.csv counts them.
  const std::string events = cli_test::read_text(work() / "out" / "events.csv");
  const auto logged = static_cast<std::size_t>(std::count(events.begin(), events.end(), '\n') - 1);
  EXPECT_EQ(status.at("event_count"), logged);
  EXPECT_EQ(get("/api/runs/" + status.at("id").get<std::string>() + "/events").body_json().size(), logged);
}

TEST_F(ServerTest, StartingWithWaitAnswersWithTheRunOnceItIsDone) {
  start();
  const Reply r = post("/api/runs?wait=60000", json{{"scenario", class158}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json done = r.body_json();
  EXPECT_EQ(done.at("status"), "done");
  EXPECT_EQ(done.at("summary"), get("/api/runs/" + done.at("id").get<std::string>()).body_json().at("summary"));
  // A run longer than the wait: 202 with its status, as a poll answers.
  const Reply running = post("/api/runs?wait=1", json{{"scenario", long_run()}});
  ASSERT_EQ(running.status, 202) << running.body;
  const json status = running.body_json();
  EXPECT_TRUE(status.at("status") == "queued" || status.at("status") == "running") << status.dump();
  EXPECT_FALSE(status.contains("summary"));
  EXPECT_EQ(post("/api/runs/" + status.at("id").get<std::string>() + "/cancel", std::string()).status, 200);
  // A bad wait starts nothing: the next run is the third.
  EXPECT_EQ(post("/api/runs?wait=soon", json{{"scenario", class158}}).status, 400);
  EXPECT_EQ(post("/api/runs", json{{"scenario", class158}}).body_json().at("id"), "r3");
}

// The f64 framing (docs/workbench.md): the JSON header and the columns of doubles after it.
struct Framed {
  json header;
  std::vector<std::vector<double>> columns;
};

Framed unframe(const std::string& body, std::size_t columns) {
  const std::size_t newline = body.find('\n');
  EXPECT_NE(newline, std::string::npos);
  EXPECT_EQ((newline + 1) % 8, 0u) << "the columns start off a multiple of 8 bytes";
  Framed f{json::parse(body.substr(0, newline)), {}};
  const std::size_t rows = f.header.at("rows");
  EXPECT_EQ(body.size(), newline + 1 + rows * columns * sizeof(double));
  for (std::size_t c = 0; c < columns; ++c) {
    std::vector<double> column(rows);
    // (memcpy to an empty vector's data(), a null pointer, is undefined even for 0 bytes)
    if (rows != 0)
      std::memcpy(column.data(), body.data() + newline + 1 + c * rows * sizeof(double), rows * sizeof(double));
    f.columns.push_back(std::move(column));
  }
  return f;
}

// Series are sent in pieces of ~64 kB as they are made: over many pieces the
// JSON and f64 forms still carry every recorded value, and the JSON parses.
TEST_F(ServerTest, SeriesSentInManyPiecesAreTheRecordedValues) {
  start();
  json fine = class158;
  fine["simulation"] = {
      {"time_step", 0.001}, {"output_interval", 0.001}, {"outputs", {"speed", "position", "ws*.creepage"}}};
  const std::string id = run_to_end(fine).at("id");
  const std::string names = "/signals?names=speed,ws*.creepage";
  const Reply text = get("/api/runs/" + id + names);
  const Reply binary = get("/api/runs/" + id + names + "&format=f64");
  ASSERT_GT(binary.body.size(), std::size_t{20} << 16) << "too short to span many pieces";
  const json j = json::parse(text.body);
  const std::size_t columns = 2 + j.at("signals").size();
  const Framed f = unframe(binary.body, columns);
  const std::size_t rows = f.header.at("rows");
  ASSERT_EQ(j.at("time").size(), rows);
  for (std::size_t row = 0; row < rows; ++row) {
    ASSERT_EQ(j["time"][row].get<double>(), f.columns[0][row]);
    ASSERT_EQ(j["position"][row].get<double>(), f.columns[1][row]);
    for (std::size_t s = 0; s + 2 < columns; ++s) {
      ASSERT_EQ(j["signals"][s]["values"][row].get<double>(), f.columns[s + 2][row]) << "row " << row;
    }
  }
  // A run that recorded no position sends null for it, and the text still parses.
  json bare = class158;
  bare["simulation"] = {{"outputs", {"speed"}}};
  const std::string bare_id = run_to_end(bare).at("id");
  const json b = json::parse(get("/api/runs/" + bare_id + "/signals?names=speed").body);
  EXPECT_TRUE(b.at("position").is_null());
  EXPECT_EQ(b.at("signals").size(), 1u);
  EXPECT_EQ(b["signals"][0]["values"].size(), b.at("time").size());
}

TEST_F(ServerTest, BinarySignalsAreTheRecordedValues) {
  start();
  const std::string id = run_to_end(class158).at("id");
  const Reply r = get("/api/runs/" + id + "/signals?names=speed,ws1.creepage&format=f64");
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 500);
  EXPECT_EQ(r.content_type, "application/octet-stream");
  const io::LoadedScenario loaded = io::load_scenario_json(class158.dump(), "here");
  const RunResult here = labrador::run(loaded.model);
  const Recorder& rec = *here.recording;
  // time, position, speed, ws1.creepage
  const Framed f = unframe(r.body, 4);
  ASSERT_EQ(f.header.at("rows"), rec.rows());
  EXPECT_EQ(f.header.at("columns"), json({"time", "position", "speed", "ws1.creepage"}));
  ASSERT_EQ(f.header.at("signals").size(), 2u);
  EXPECT_EQ(f.header.at("signals")[1].at("name"), "ws1.creepage");
  EXPECT_EQ(f.header.at("signals")[1].at("unit"), "1");
  const std::size_t position = *rec.find_column("position");
  const std::size_t speed = *rec.find_column("speed");
  const std::size_t creepage = *rec.find_column("ws1.creepage");
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    ASSERT_EQ(f.columns[0][row], rec.time(row));
    ASSERT_EQ(f.columns[1][row], rec.value(row, position));
    ASSERT_EQ(f.columns[2][row], rec.value(row, speed));
    ASSERT_EQ(f.columns[3][row], rec.value(row, creepage)) << "row " << row;
  }
}

TEST_F(ServerTest, BinaryEventsAreTheEventLog) {
  start();
  // The leaf patch makes the WSP release and re-apply.
  const json leaf = get("/api/library/class158-leaf-patch").body_json().at("scenario");
  const json status = run_to_end(leaf);
  const std::string id = status.at("id");
  const json listed = get("/api/runs/" + id + "/events").body_json();
  const Reply r = get("/api/runs/" + id + "/events?format=f64");
  ASSERT_EQ(r.status, 200);
  const Framed f = unframe(r.body, 5);
  ASSERT_EQ(f.header.at("rows"), listed.size());
  ASSERT_GT(listed.size(), 0u);
  EXPECT_EQ(status.at("event_count"), listed.size());
  EXPECT_EQ(f.header.at("columns"), json({"time", "position", "event", "number", "vehicle"}));
  for (std::size_t i = 0; i < listed.size(); ++i) {
    EXPECT_EQ(f.columns[0][i], listed[i].at("time").get<double>());
    EXPECT_EQ(f.columns[1][i], listed[i].at("position").get<double>());
    EXPECT_EQ(f.header.at("kinds").at(static_cast<std::size_t>(f.columns[2][i])), listed[i].at("event"));
    EXPECT_EQ(f.columns[3][i], listed[i].at("number").get<double>());
    EXPECT_EQ(f.columns[4][i], listed[i].at("vehicle").get<double>());
  }
}

TEST_F(ServerTest, BinaryEventsOfARunWithoutEvents) {
  start();
  const json status = run_to_end(class158);  // dry: the WSP never acts
  ASSERT_EQ(status.at("event_count"), 0u);
  const Framed f = unframe(get("/api/runs/" + status.at("id").get<std::string>() + "/events?format=f64").body, 5);
  EXPECT_EQ(f.header.at("rows"), 0u);
  EXPECT_EQ(f.header.at("columns").size(), 5u);
  EXPECT_EQ(f.columns.size(), 5u);
}

TEST_F(ServerTest, AnswersAreNotCompressed) {
  start();
  const std::string id = run_to_end(class158).at("id");
  // A browser accepts Brotli; compressing costs far more than it saves on loopback.
  const httplib::Headers browser = {{"Accept-Encoding", "gzip, deflate, br"}};
  client_->set_decompress(false);
  for (const std::string& path :
       std::vector<std::string>{"/api/runs/" + id, "/api/runs/" + id + "/signals?names=speed", "/api/schema"}) {
    const httplib::Result r = client_->Get(path.c_str(), browser);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
    EXPECT_FALSE(r->has_header("Content-Encoding")) << path << ": " << r->get_header_value("Content-Encoding");
    EXPECT_TRUE(json::accept(r->body)) << path;
  }
  // The page and its assets, as embedded.
  const httplib::Result page = client_->Get("/", browser);
  ASSERT_TRUE(page);
  EXPECT_FALSE(page->has_header("Content-Encoding"));
  EXPECT_EQ(page->body, server::find_web_file("index.html").value_or(server::placeholder_page));
  for (const io::EmbeddedFile& f : server::web_files()) {
    const httplib::Result r = client_->Get(("/assets/" + std::string(f.path)).c_str(), browser);
    ASSERT_TRUE(r) << f.path;
    EXPECT_FALSE(r->has_header("Content-Encoding")) << f.path;
    EXPECT_EQ(r->body, f.text) << f.path;
  }
}

TEST_F(ServerTest, SignalsAreTheRecordedValues) {
  start();
  const std::string id = run_to_end(class158).at("id");
  const Reply r = get("/api/runs/" + id + "/signals?names=speed,ws1.creepage,ws*.adhesion");
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 500);
  const json j = r.body_json();
  // The same scenario run here: every value bit for bit.
  const io::LoadedScenario loaded = io::load_scenario_json(class158.dump(), "here");
  const RunResult here = labrador::run(loaded.model);
  const Recorder& rec = *here.recording;
  ASSERT_EQ(j.at("time").size(), rec.rows());
  const json& signals = j.at("signals");
  ASSERT_EQ(signals.size(), 2u + loaded.model.wheelsets.size());
  EXPECT_EQ(signals[0].at("name"), "speed");
  EXPECT_EQ(signals[0].at("unit"), "m/s");
  // In the order of the signal table, then by place (simulation/output_selection.hpp).
  EXPECT_EQ(signals[1].at("name"), "ws1.adhesion");
  EXPECT_EQ(signals.back().at("name"), "ws1.creepage");
  for (const json& s : signals) {
    const std::size_t column = *rec.find_column(s.at("name").get<std::string>());
    ASSERT_EQ(s.at("values").size(), rec.rows());
    for (std::size_t row = 0; row < rec.rows(); ++row) {
      ASSERT_EQ(s.at("values")[row].get<double>(), rec.value(row, column)) << s.at("name") << " row " << row;
    }
  }
  const std::size_t position = *rec.find_column("position");
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    ASSERT_EQ(j.at("time")[row].get<double>(), rec.time(row));
    ASSERT_EQ(j.at("position")[row].get<double>(), rec.value(row, position));
  }
}

TEST_F(ServerTest, DownloadsAreTheFilesOfLabradorRun) {
  start();
  const std::string id = run_to_end(class158).at("id");
  const Reply toml = get("/api/runs/" + id + "/files/scenario.toml");
  ASSERT_EQ(toml.status, 200);
  // The resolved scenario reads back to the model that ran.
  const io::LoadedScenario loaded = io::load_scenario_json(class158.dump(), "here");
  EXPECT_TRUE(io::load_scenario_text(toml.body, "back").model == loaded.model);
  EXPECT_TRUE(io::load_scenario_json(get("/api/runs/" + id + "/files/scenario.json").body, "back").model ==
              loaded.model);
  const Reply csv = get("/api/runs/" + id + "/files/timeseries.csv");
  ASSERT_EQ(csv.status, 200);
  EXPECT_TRUE(csv.body.starts_with("time [s],")) << csv.body.substr(0, 100);
  EXPECT_EQ(csv.content_type.substr(0, 8), "text/csv");
  const Reply h5 = get("/api/runs/" + id + "/files/timeseries.h5");
  ASSERT_EQ(h5.status, 200);
  EXPECT_TRUE(h5.body.starts_with("\x89HDF\r\n")) << "not an HDF5 file";
  EXPECT_TRUE(cli_test::entries(root_ / "results").empty()) << "the temporary HDF5 file is left behind";
  const json summary = json::parse(get("/api/runs/" + id + "/files/summary.json").body);
  EXPECT_EQ(summary.at("stopping_distance_m").get<double>(),
            labrador::stopping_distance(loaded.model, labrador::run(loaded.model, {false})));
  EXPECT_TRUE(get("/api/runs/" + id + "/files/events.csv").body.starts_with("time [s],position [m],event"));
}

TEST_F(ServerTest, ServesThePageAndItsAssetsWithTheirTypes) {
  start();
  const Reply page = get("/");
  ASSERT_EQ(page.status, 200);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  EXPECT_NE(page.body.find("<html"), std::string::npos);
  for (const io::EmbeddedFile& f : server::web_files()) {
    const Reply r = get("/assets/" + std::string(f.path));
    EXPECT_EQ(r.status, 200) << f.path;
    EXPECT_EQ(r.body, f.text) << f.path;
    EXPECT_EQ(r.content_type, server::content_type(f.path)) << f.path;
  }
  EXPECT_EQ(server::content_type("app.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(server::content_type("style.css"), "text/css; charset=utf-8");
  EXPECT_EQ(server::content_type("logo.svg"), "image/svg+xml");
  EXPECT_EQ(get("/assets/no-such-file.js").status, 404);
  EXPECT_EQ(get("/api/version").body_json().at("version"), "test");
}

}  // namespace
}  // namespace labrador::server_test
