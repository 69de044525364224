// A condition's results do not depend on the other conditions of its sweep (issue #12 item 5): the
// section table's grid is the hull's, not the sweep's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <vector>

#include "engine/hull/hydrostatics.hpp"
#include "engine/sweep/sweep_graph.hpp"
#include "tests/support/sample_hulls.hpp"

namespace seasweep::engine {
namespace {

class MemorySink : public ResultSink {
 public:
  void write(std::size_t, const ConditionResult& r) override { results[r.condition_id] = r; }
  std::map<std::size_t, ConditionResult> results;
};

// The motions of (heading, Fn, lambda/H = 50) at each of `ratios` from a sweep over `matrix`.
std::vector<std::complex<double>> motions_in_sweep(const ShipModel& ship, const ConditionMatrix& matrix,
                                                   double heading, double froude,
                                                   const std::vector<double>& ratios) {
  SweepPlan plan;
  plan.hulls = {&ship};
  plan.matrix = matrix;
  for (std::size_t id = 0; id < plan.grid().size(); ++id) plan.conditions.push_back(id);
  MemorySink sink;
  run_sweep(plan, sink);
  const auto at = [](const std::vector<double>& v, double x) {
    return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  const std::size_t id =
      plan.grid().id({0, at(matrix.headings_deg, heading), at(matrix.froude_numbers, froude), 0});
  const ConditionResult& r = sink.results.at(id);
  EXPECT_EQ(r.status, ConditionStatus::ok) << r.message;
  std::vector<std::complex<double>> out;
  for (double ratio : ratios) {
    const std::size_t w = at(matrix.wavelength_ratios, ratio);
    for (int j = 0; j < 6; ++j) out.push_back(r.motion.at(w * 6 + static_cast<std::size_t>(j)));
  }
  return out;
}

TEST(SweepGridIndependence, HeadSeasAtFroudePointTwoAgreeAloneAndInAWiderSweep) {
  // Wigley I, 21 stations; 16 grid frequencies keep the test fast (the count is the hull's, not the sweep's).
  const Hull hull = test::wigley_hull({}, 21, 9, 1025.0);
  const Buoyancy buoyancy = compute_buoyancy(hull);
  AnalysisOptions options;
  options.frequency_grid.count = 16;
  const ShipModel ship{
      "wigley",
      hull,
      WholeShipMass{1025.0 * buoyancy.volume, 0.105, 0.75, 0.75, 0.0, buoyancy.zb, std::nullopt},
      {},
      {},
      options,
      {},
      {}};
  const std::vector<double> ratios{0.5, 0.75, 1.0, 1.25, 1.5, 2.0};
  // Alone: head seas, Fn 0.2, these wavelengths only (|omega_e| sqrt(L/g) 1.9-5.1).
  const ConditionMatrix alone{{180.0}, {0.2}, {50.0}, ratios};
  // Together with following seas at Fn 0.4 (omega_e through zero at lambda/L = 1.0) and shorter and
  // longer waves (|omega_e| sqrt(L/g) up to 11.8).
  const ConditionMatrix wider{
      {180.0, 0.0}, {0.2, 0.4}, {50.0}, {0.3, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 4.0, 8.0}};
  const auto a = motions_in_sweep(ship, alone, 180.0, 0.2, ratios);
  const auto b = motions_in_sweep(ship, wider, 180.0, 0.2, ratios);
  ASSERT_EQ(a.size(), b.size());
  // Issue #12: the same condition in two sweeps agrees to 0.1 % of each motion's largest value.
  constexpr double kSweepIndependence = 0.001;
  for (int j : {2, 4}) {  // heave and pitch (head seas: the lateral modes are zero)
    double scale = 0.0, worst = 0.0;
    for (std::size_t w = 0; w < ratios.size(); ++w) scale = std::max(scale, std::abs(a[w * 6 + j]));
    for (std::size_t w = 0; w < ratios.size(); ++w) {
      const double d = std::abs(a[w * 6 + j] - b[w * 6 + j]);
      worst = std::max(worst, d / scale);
      EXPECT_LE(d, kSweepIndependence * scale) << "mode " << j + 1 << " lambda/L " << ratios[w];
    }
    std::printf("mode %d: largest difference between the sweeps %.2e of the largest motion\n", j + 1, worst);
  }
}

}  // namespace
}  // namespace seasweep::engine
