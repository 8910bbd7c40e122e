// Stepping allocates no memory (STYLE.md "Hot loop"; Drake's limit_malloc).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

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

TEST(NoAllocation, StepAllocatesNothingThroughAFullSlideStop) {
  const auto s = testing::load(
      "name = \"no alloc\"\n[train]\npreset = \"class158-tare\"\nunits = 2\n"
      "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
      "[[environment.adhesion]]\nto = \"200 m\"\ncondition = \"dry\"\n"
      "[[environment.adhesion]]\nfrom = \"200 m\"\ncondition = \"wet\"\nmu0 = 0.05\n"
      "[[environment.gradient]]\nto = \"100 m\"\ngradient = 0\n"
      "[[environment.gradient]]\nfrom = \"100 m\"\ngradient = \"1 in 70 falling\"\n");
  State state = initial_state(s.model);
  StepOutputs out = make_step_outputs(s.model);

  allocations = 0;
  counting = true;
  StepResult result;
  long steps = 0;
  do {
    result = step(s.model, state, out);
    ++steps;
  } while (result.status == StepStatus::running && steps < 1'000'000);
  counting = false;

  EXPECT_EQ(result.status, StepStatus::standstill);
  EXPECT_GT(steps, 1000);
  EXPECT_EQ(allocations.load(), 0);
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
