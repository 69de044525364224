// The section cache (io/sweep/section_cache.hpp) and the sweep's precomputed cells
// (engine/sweep/section_cells.hpp, SweepPlan::section_cells).
#include "io/sweep/section_cache.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "engine/condition/prepared_hull.hpp"
#include "engine/sweep/section_cells.hpp"
#include "engine/sweep/sweep_graph.hpp"
#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"
#include "tests/support/sample_hulls.hpp"

namespace seasweep::io {
namespace {

using engine::SectionCell;

engine::ShipModel wigley_ship() {
  engine::Hull hull = test::wigley_hull({}, 11, 9, 1025.0);
  const engine::Buoyancy b = engine::compute_buoyancy(hull);
  engine::AnalysisOptions options;
  options.frequency_grid.count = 8;  // a coarse grid keeps the test fast; accuracy is not under test here
  return engine::ShipModel{
      "w", hull, engine::WholeShipMass{1025.0 * b.volume, 0.105, 0.75, 0.75, 0.0, b.zb, std::nullopt},
      {},  {},   options,
      {},  {}};
}

class Collect : public engine::ResultSink {
 public:
  void write(std::size_t, const engine::ConditionResult& r) override { results[r.condition_id] = r; }
  std::map<std::size_t, engine::ConditionResult> results;
};

template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_bytes(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(a[0])) == 0;
}

std::string config_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

TEST(SectionCache, CellsReadBackBitForBit) {
  const engine::ShipModel ship = wigley_ship();
  const std::vector<SectionCell> cells = engine::solve_section_cells(ship, {}, 2);
  testing::TempDir dir;
  const std::string path = section_cache_path(dir.path().string(), "wigley 1");
  EXPECT_EQ(std::filesystem::path(path).filename(), "wigley_1.sections");
  const std::string key = section_cache_key(ship, "ab", {});
  write_section_cache(path, "wigley 1", key, cells);
  const std::vector<SectionCell> back = read_section_cache(path, "wigley 1", key, cells.size());
  ASSERT_EQ(back.size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const engine::SectionSolution &a = cells[i].solution, &b = back[i].solution;
    EXPECT_EQ(std::memcmp(&a.coefficients, &b.coefficients, sizeof a.coefficients), 0) << i;
    EXPECT_TRUE(same_bytes(a.psi_heave, b.psi_heave) && same_bytes(a.sigma_roll, b.sigma_roll)) << i;
    EXPECT_TRUE(same_bytes(a.rule.nodes, b.rule.nodes) && same_bytes(a.rule.weights, b.rule.weights)) << i;
    EXPECT_EQ(a.panels.size(), b.panels.size());
    EXPECT_EQ(a.lid.size(), b.lid.size());
    EXPECT_EQ(a.wave_roll, b.wave_roll);
    EXPECT_EQ(a.method, b.method);
    EXPECT_TRUE(same_bytes(cells[i].offset_potentials, back[i].offset_potentials)) << i;
  }
}

TEST(SectionCache, TheKeyChangesWithTheHullFileAndTheNumerics) {
  const engine::ShipModel ship = wigley_ship();
  const std::string key = section_cache_key(ship, "ab", {});
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(key, section_cache_key(ship, "ab", {}));
  EXPECT_NE(key, section_cache_key(ship, "cd", {}));
  engine::CloseFitOptions more_gauss;
  more_gauss.gauss_points = 6;
  EXPECT_NE(key, section_cache_key(ship, "ab", more_gauss));
  engine::ShipModel finer = ship;
  finer.options.frequency_grid.count = 9;
  EXPECT_NE(key, section_cache_key(finer, "ab", {}));
}

TEST(SectionCache, AnotherKeyOrADamagedFileIsRefusedWithTheReason) {
  const engine::ShipModel ship = wigley_ship();
  const std::vector<SectionCell> cells = engine::solve_section_cells(ship, {}, 2);
  testing::TempDir dir;
  const std::string path = dir.file("w.sections");
  const std::string key = section_cache_key(ship, "ab", {});
  write_section_cache(path, "w", key, cells);
  const std::string other = section_cache_key(ship, "cd", {});
  EXPECT_NE(config_error([&] {
              read_section_cache(path, "w", other, cells.size());
            }).find("was built for hull 'w' with key"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              read_section_cache(path, "v", key, cells.size());
            }).find("but this sweep's hull 'v'"),
            std::string::npos);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 1);
  EXPECT_NE(config_error([&] {
              read_section_cache(path, "w", key, cells.size());
            }).find("the section cache is damaged"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              read_section_cache(dir.file("none.sections"), "w", key, cells.size());
            }).find("no section cache for hull 'w'"),
            std::string::npos);
}

TEST(SectionCache, ASweepFromCachedCellsIsBitIdenticalToOneThatSolvesThem) {
  const engine::ShipModel ship = wigley_ship();
  engine::SweepPlan plan;
  plan.hulls = {&ship};
  plan.matrix = {{180.0, 90.0}, {0.2}, {50.0}, {0.5, 1.0, 2.0}};
  plan.solve_options.coefficients = true;
  for (std::size_t id = 0; id < plan.grid().size(); ++id) plan.conditions.push_back(id);
  Collect own, cached;
  engine::run_sweep(plan, own);
  testing::TempDir dir;
  const std::string path = dir.file("w.sections"), key = section_cache_key(ship, "ab", {});
  write_section_cache(path, "w", key, engine::solve_section_cells(ship, {}, 1));
  const std::vector<SectionCell> back =
      read_section_cache(path, "w", key, 9 * 8);  // 9 interior sections x 8 frequencies
  plan.section_cells = {std::make_shared<const std::vector<SectionCell>>(back)};
  engine::run_sweep(plan, cached);
  ASSERT_EQ(cached.results.size(), own.results.size());
  for (const auto& [id, r] : own.results) {
    const engine::ConditionResult& c = cached.results.at(id);
    EXPECT_EQ(r.status, c.status);
    EXPECT_TRUE(same_bytes(r.motion, c.motion)) << id;
    EXPECT_TRUE(same_bytes(r.added_mass, c.added_mass) && same_bytes(r.excitation, c.excitation)) << id;
  }
}

}  // namespace
}  // namespace seasweep::io
