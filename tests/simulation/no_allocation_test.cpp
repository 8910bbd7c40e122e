// Stepping allocates no memory (STYLE.md "Hot loop"; Drake's limit_malloc).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "io/embedded_files.hpp"
#include "io/scenario_loader.hpp"
#include "plugin_host/wsp_plugin_host.hpp"
#include "simulation/step.hpp"
#include "support/scenarios.hpp"

namespace {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};
}  // namespace

// Counts every allocation made through operator new while `counting` is set.
void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace labrador {
namespace {

long steps_allocating(const io::LoadedScenario& s, StepStatus& status, const ExternalInputs& inputs = {}) {
  State state = initial_state(s.model);
  StepOutputs out = make_step_outputs(s.model);
  allocations = 0;
  counting = true;
  StepResult result;
  long steps = 0;
  do {
    result = step(s.model, inputs, state, out);
    ++steps;
  } while (result.status == StepStatus::running && steps < 1'000'000);
  counting = false;
  status = result.status;
  EXPECT_GT(steps, 1000);
  return allocations.load();
}

// WSP (estimated reference, bogie channels), sanders, load transfer,
// dynamic brake with train blending, compensating allocation, sand layer and recovery.
constexpr const char* every_system =
    "name = \"no alloc\"\n[train]\npreset = \"emu4\"\n"
    "allocation = { strategy = \"compensate_wsp\" }\n"
    "all_vehicles.wsp = { enabled = true, reference = \"estimated\", channel = \"bogie\" }\n"
    "all_vehicles.sander = { wheelsets = [1], mode = \"variable\" }\n"
    "all_vehicles.load_transfer = { enabled = true }\n"
    "[environment]\ninitial_speed = \"100 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
    "conditioning = { law = \"sand_layer\", recovery = \"dissipated_energy\" }\n"
    "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = 0.05\n";

TEST(NoAllocation, StepAllocatesNothingWithEveryLowAdhesionSystemAtWork) {
  const auto s = testing::load(every_system);
  StepStatus status = StepStatus::running;
  EXPECT_EQ(steps_allocating(s, status), 0);
  EXPECT_EQ(status, StepStatus::standstill);
}

TEST(NoAllocation, StepAllocatesNothingWithAWspPlugin) {
  // The example plug-in (examples/wsp-plugin/) on every channel: the call's checks allocate nothing.
  set_wsp_plugin_loader(&plugin_host::load_wsp_plugin_library);
  const auto s = io::load_scenario_file(std::string(LABRADOR_EXAMPLE_PLUGIN_DIR) + "/example-wsp-plugin.toml");
  set_wsp_plugin_loader(nullptr);
  ASSERT_TRUE(s.model.vehicles.front().wsp_plugin);
  StepStatus status = StepStatus::running;
  EXPECT_EQ(steps_allocating(s, status), 0);
  EXPECT_EQ(status, StepStatus::standstill);
}

TEST(NoAllocation, StepAllocatesNothingWithEveryExternalInputSet) {
  const auto s = testing::load(every_system);
  // simulation/external_inputs.hpp: every override in use, as a Python controller sets them.
  ExternalInputs inputs = make_external_inputs(s.model);
  inputs.brake_demand = 1.0;
  for (std::size_t j = 0; j < inputs.wsp_release.size(); ++j) {
    inputs.wsp_release[j] = j % 2 == 0;
    inputs.friction_force_demand[j] = 5000.0;
  }
  for (auto& request : inputs.sanding_request) request = true;
  StepStatus status = StepStatus::running;
  EXPECT_EQ(steps_allocating(s, status, inputs), 0);
  EXPECT_EQ(status, StepStatus::standstill);
}

TEST(NoAllocation, StepAllocatesNothingWithTheSandLayerAndContinuousSanders) {
  // RSSB T1107: two continuous variable-rate sanders on the sand_layer law.
  const auto s = testing::load(std::string(*io::find_embedded_file("library/t1107-variable2.toml")));
  StepStatus status = StepStatus::running;
  EXPECT_EQ(steps_allocating(s, status), 0);
  EXPECT_EQ(status, StepStatus::standstill);
}

TEST(NoAllocation, StepAllocatesNothingThroughAFullSlideStop) {
  const auto s = testing::load(
      "name = \"no alloc\"\n[train]\npreset = \"class158-tare\"\nunits = 2\n"
      "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
      "[[environment.adhesion]]\nto = \"200 m\"\ncondition = \"dry\"\n"
      "[[environment.adhesion]]\nfrom = \"200 m\"\ncondition = \"wet\"\nmu0 = 0.05\n"
      "[[environment.gradient]]\nto = \"100 m\"\ngradient = 0\n"
      "[[environment.gradient]]\nfrom = \"100 m\"\ngradient = \"1 in 70 falling\"\n");
  StepStatus status = StepStatus::running;
  EXPECT_EQ(steps_allocating(s, status), 0);
  EXPECT_EQ(status, StepStatus::standstill);
}

TEST(NoAllocation, StepAllocatesNothingWithEachControllerOnValvesAsFitted) {
  for (const std::string controller : {"paper", "slip_deceleration", "peak_seeking"}) {
    const auto s = testing::load(
        "name = \"no alloc\"\n[train]\npreset = \"class158-tare\"\n"
        "all_vehicles.wsp = { enabled = true, reference = \"estimated\", valves = { enabled = true }, controller = \"" +
        controller +
        "\" }\n[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
        "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = 0.05\n");
    StepStatus status = StepStatus::running;
    EXPECT_EQ(steps_allocating(s, status), 0) << controller;
    EXPECT_EQ(status, StepStatus::standstill) << controller;
  }
}

TEST(NoAllocation, TheCounterSeesAllocations) {
  // The check above could not fail if operator new were not replaced.
  allocations = 0;
  counting = true;
  auto* p = new std::vector<double>(100);
  counting = false;
  delete p;
  EXPECT_GE(allocations.load(), 2);
}

}  // namespace
}  // namespace labrador
