// Batches on several threads give exactly what runs one at a time give.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <stdexcept>

#include "io/embedded_files.hpp"
#include "io/scenario_loader.hpp"
#include "studies/batch.hpp"

namespace labrador::studies {
namespace {

TEST(Batch, ParallelForRunsEveryJobOnceAndReportsProgress) {
  std::vector<std::atomic<int>> calls(50);
  std::size_t last = 0;
  parallel_for(
      calls.size(), 2, [&](std::size_t i) { ++calls[i]; }, [&](std::size_t finished) { last = finished; });
  for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
  EXPECT_EQ(last, calls.size());
}

TEST(Batch, AFailingJobIsRethrownAfterTheOthersFinish) {
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(10, 2,
                            [&](std::size_t i) {
                              ++ran;
                              if (i == 3) throw std::runtime_error("job 3");
                            }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 10);
}

TEST(Batch, OneAndTwoThreadsGiveBitIdenticalResults) {
  std::vector<io::LoadedScenario> loaded;
  for (const char* name : {"library/class158-low-adhesion-wsp-sanding.toml", "library/emu4-low-adhesion-blending.toml",
                           "library/class158-leaf-patch.toml", "validation/full-slide.toml"}) {
    loaded.push_back(io::load_scenario_text(*io::find_embedded_file(name), name));
  }
  std::vector<const Model*> models;
  for (const auto& l : loaded) models.push_back(&l.model);
  const std::vector<RunResult> one = run_all(models, 1);
  const std::vector<RunResult> two = run_all(models, 2);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Recorder& a = *one[i].recording;
    const Recorder& b = *two[i].recording;
    ASSERT_EQ(a.rows(), b.rows());
    for (std::size_t row = 0; row < a.rows(); ++row) {
      for (std::size_t c = 0; c < a.columns().size(); ++c) {
        const double x = a.value(row, c);
        const double y = b.value(row, c);
        ASSERT_EQ(std::memcmp(&x, &y, sizeof x), 0) << i << " " << a.columns()[c].name;
      }
    }
  }
}

}  // namespace
}  // namespace labrador::studies
