// summary.json's measures and events.csv, through the real command line:
// the adhesion utilisation, dynamic brake isolation only where a dynamic
// brake is fitted (issue 8), and an event log that parses, is in time order,
// lies within the run and agrees with the summary's WSP counters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "io/embedded_files.hpp"

namespace labrador::cli_test {
namespace {

struct Event {
  double time = 0.0;
  double position = 0.0;
  std::string event;
  std::string subject;
  int number = 0;
  int vehicle = 0;
};

double number(const std::string& cell) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(cell.c_str(), &end);
  EXPECT_TRUE(!cell.empty() && end == cell.c_str() + cell.size() && errno == 0) << "not a number: \"" << cell << "\"";
  return x;
}

std::vector<Event> read_events(const fs::path& p) {
  std::istringstream in(read_text(p));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time [s],position [m],event,subject,number,vehicle");
  std::vector<Event> events;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    EXPECT_EQ(cells.size(), 6u) << line;
    if (cells.size() != 6) continue;
    events.push_back({number(cells[0]), number(cells[1]), cells[2], cells[3], static_cast<int>(number(cells[4])),
                      static_cast<int>(number(cells[5]))});
  }
  return events;
}

class CliSummaryEvents : public CliTest {
 protected:
  // Runs a scenario of the library, written out as a user's file.
  fs::path run_library(const std::string& name) {
    const fs::path file = scenario(name + ".toml", std::string(*io::find_embedded_file("library/" + name + ".toml")));
    const fs::path out = work() / name;
    const CommandResult r = labrador("run -q " + quoted(file.string()) + " -o " + quoted(out.string()));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
};

TEST_F(CliSummaryEvents, EventsAgreeWithTheSummaryAndLieWithinTheRun) {
  const fs::path out = run_library("class158-low-adhesion-wsp");
  const nlohmann::json s = nlohmann::json::parse(read_text(out / "summary.json"));
  const std::vector<Event> events = read_events(out / "events.csv");
  ASSERT_FALSE(events.empty());

  std::map<int, int> releases;
  std::map<int, int> reapplications;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    if (i > 0) {
      EXPECT_GE(e.time, events[i - 1].time) << "row " << i + 2 << " out of time order";
    }
    EXPECT_GT(e.time, 0.0);
    EXPECT_LE(e.time, s.at("stopping_time_s").get<double>());
    EXPECT_GE(e.position, 0.0);
    EXPECT_LE(e.position, s.at("stopping_distance_m").get<double>()) << "the run starts at 0 m";
    EXPECT_GE(e.number, 1);
    EXPECT_GE(e.vehicle, 1);
    if (e.event == "wsp_release") ++releases[e.number];
    if (e.event == "wsp_reapply") ++reapplications[e.number];
    if (e.event.rfind("wsp_", 0) == 0) {
      EXPECT_EQ(e.subject, "channel");
    }
    if (e.event.rfind("lock_", 0) == 0) {
      EXPECT_EQ(e.subject, "wheelset");
    }
  }
  const nlohmann::json& channels = s.at("wsp").at("channels");
  ASSERT_FALSE(channels.empty());
  int cycles = 0;
  for (const nlohmann::json& c : channels) {
    const int channel = c.at("channel").get<int>();
    EXPECT_GT(c.at("releases").get<int>(), 0);
    EXPECT_EQ(releases[channel], c.at("releases").get<int>()) << "channel " << channel;
    EXPECT_EQ(reapplications[channel], c.at("reapplications").get<int>()) << "channel " << channel;
    cycles += releases[channel];
  }
  EXPECT_EQ(cycles, s.at("wsp").at("cycles").get<int>());
  // The train enters the adhesion segments in turn: the low-adhesion section, then dry rail again.
  std::vector<int> segments;
  for (const Event& e : events) {
    if (e.event == "adhesion_segment") segments.push_back(e.number);
  }
  EXPECT_EQ(segments, (std::vector<int>{2, 3}));
}

TEST_F(CliSummaryEvents, SummaryHoldsUtilisationSlideAndSandMeasures) {
  const fs::path out = run_library("class158-low-adhesion-wsp-sanding");
  const nlohmann::json s = nlohmann::json::parse(read_text(out / "summary.json"));
  const double utilisation = s.at("adhesion_utilisation").get<double>();
  EXPECT_GT(utilisation, 0.0);
  EXPECT_LE(utilisation, 1.0);
  double slid = 0.0;
  for (const nlohmann::json& w : s.at("wheelsets")) {
    EXPECT_GE(w.at("slide_distance_m").get<double>(), 0.0);
    EXPECT_GE(w.at("slide_time_s").get<double>(), 0.0);
    slid += w.at("slide_distance_m").get<double>();
  }
  EXPECT_GT(slid, 0.0);
  const nlohmann::json& sanders = s.at("sanding").at("sanders");
  ASSERT_FALSE(sanders.empty());
  for (const nlohmann::json& k : sanders) EXPECT_GT(k.at("sand_used_kg").get<double>(), 0.0);
  for (const char* sink : {"friction_brake", "dynamic_brake", "drag", "gradient", "wheel_rail_slip"}) {
    EXPECT_TRUE(s.at("energy_J").contains(sink)) << sink;
  }
}

TEST_F(CliSummaryEvents, DynamicBrakeIsolationIsReportedOnlyWhereOneIsFitted) {
  // Class 158: no dynamic brake, so no channel says whether it isolated one.
  const fs::path dmu = run_library("class158-low-adhesion-wsp");
  const nlohmann::json dmu_summary = nlohmann::json::parse(read_text(dmu / "summary.json"));
  for (const nlohmann::json& c : dmu_summary.at("wsp").at("channels")) {
    EXPECT_FALSE(c.contains("dynamic_brake_isolated")) << c.dump();
  }
  // 4-car EMU: the driving and motor cars have one, the trailer (vehicle 2) has none.
  const fs::path emu = run_library("emu4-low-adhesion-blending");
  const nlohmann::json s = nlohmann::json::parse(read_text(emu / "summary.json"));
  const nlohmann::json& wheelsets = s.at("wheelsets");
  int isolated = 0;
  for (const nlohmann::json& c : s.at("wsp").at("channels")) {
    const std::size_t first = c.at("wheelsets").at(0).get<std::size_t>();
    const int vehicle = wheelsets.at(first - 1).at("vehicle").get<int>();
    EXPECT_EQ(c.contains("dynamic_brake_isolated"), vehicle != 2) << c.dump();
    isolated += c.value("dynamic_brake_isolated", false);
  }
  int events = 0;
  for (const Event& e : read_events(emu / "events.csv")) events += e.event == "dynamic_brake_isolated";
  EXPECT_GT(isolated, 0);
  EXPECT_EQ(events, isolated);
}

}  // namespace
}  // namespace labrador::cli_test
