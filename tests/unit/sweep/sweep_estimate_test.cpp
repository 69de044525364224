#include "io/sweep/sweep_estimate.hpp"

#include <gtest/gtest.h>

#include "engine/section/frequency_grid.hpp"
#include "engine/strip/condition_result.hpp"
#include "io/input_limits.hpp"

namespace seasweep::io {
namespace {

// The estimate sums a few thousand terms: round-off only.
constexpr double kSumRoundOff = 1e-9;

TEST(SweepEstimate, CountsTheBenchmarkSweepFromItsConfig) {
  const SweepConfig c = read_sweep_config(SEASWEEP_SOURCE_DIR "/configs/sweeps/90-benchmark.toml");
  const SweepEstimate e = estimate_sweep(c, 2);
  EXPECT_EQ(e.hulls, 1u);
  EXPECT_EQ(e.conditions, 7u * 3u * 2u);
  EXPECT_EQ(e.wavelengths, 30u);
  EXPECT_EQ(e.section_cells,
            39u * static_cast<std::size_t>(engine::kDefaultFrequencyCount));  // 41 stations carry 39 strips
  // The motions alone: conditions x wavelengths x 6 complex doubles.
  EXPECT_GT(e.store_bytes, std::uint64_t{42} * 30 * engine::kDegreesOfFreedom * 2 * 8);
  EXPECT_EQ(e.threads, 2);
  // The cells at 6.5 ms and 42 x 30 x 39 section-wavelengths at 16.3 us.
  EXPECT_NEAR(e.cpu_seconds,
              39.0 * engine::kDefaultFrequencyCount * kBenchSecondsPerSectionCell +
                  42.0 * 30 * 39 * kBenchSecondsPerSectionWavelength,
              kSumRoundOff);
  EXPECT_TRUE(limit_problems(e).empty());
}

TEST(SweepEstimate, NamesEveryLimitItExceeds) {
  SweepEstimate e;
  e.conditions = kMaxConditions + 1;
  e.store_bytes = kMaxStoreBytes + 1;
  e.memory_bytes = kMaxMemoryBytes + 1;
  const std::vector<std::string> p = limit_problems(e);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NE(p[0].find("kMaxConditions"), std::string::npos) << p[0];
  EXPECT_NE(p[1].find("kMaxStoreBytes"), std::string::npos) << p[1];
  EXPECT_NE(p[2].find("kMaxMemoryBytes"), std::string::npos) << p[2];
}

TEST(ByteText, UsesBinaryUnitsWithThreeSignificantDigits) {
  EXPECT_EQ(byte_text(512), "512 B");
  EXPECT_EQ(byte_text(1536), "1.5 KiB");
  EXPECT_EQ(byte_text(std::uint64_t{1} << 40), "1 TiB");
}

}  // namespace
}  // namespace seasweep::io
