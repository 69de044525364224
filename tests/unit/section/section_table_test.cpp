#include "engine/section/section_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/errors.hpp"
#include "engine/section/standard_shapes.hpp"

namespace seasweep::engine {
namespace {

constexpr double kSameSolve = 1e-12;  // one discrete system solved twice (with and without the offset points)

SectionTableInput small_input() {
  SectionTableInput input;
  input.contours = {semicircle_contour(1.0, 8), rectangle_contour(2.0, 0.8)};
  input.kinds = {SectionKind::surface_piercing, SectionKind::surface_piercing};
  input.omegas = {1.0, 2.0, 3.5, 5.0};  // 5 rad/s lies above pi g / B for both sections: a lid
  input.options.panels_per_segment = 2;
  return input;
}

TEST(SectionTableBuilder, AssemblesIndependentlySolvedCellsIntoTheSameTableAsTheSerialBuild) {
  const SectionTableInput input = small_input();
  const SectionTableBuilder builder(input);
  ASSERT_EQ(builder.section_count(), 2u);
  ASSERT_EQ(builder.frequency_count(), 4u);
  std::vector<SectionCell> cells(8);
  for (std::size_t k = 8; k-- > 0;) cells[k] = builder.solve_cell(k / 4, k % 4);  // any order
  const SectionTable parallel = builder.assemble(std::move(cells));
  const SectionTable serial = build_section_table(input);
  for (double omega : {1.2, 2.5}) {
    EXPECT_EQ(parallel.coefficients(1, omega).a33, serial.coefficients(1, omega).a33);
    EXPECT_EQ(parallel.at(0, omega).psi_roll, serial.at(0, omega).psi_roll);
  }
}

TEST(SectionTable, ReturnsTheSolvedCellsAtTheGridFrequencies) {
  const SectionTable table = build_section_table(small_input());
  const SectionTableBuilder builder(small_input());
  for (std::size_t f = 0; f < 4; ++f) {
    const SectionCell cell = builder.solve_cell(1, f);  // the table keeps no potentials in its cells
    const SectionState state = table.at(1, table.omegas()[f]);
    EXPECT_EQ(table.cell(1, f).solution.coefficients.b22, cell.solution.coefficients.b22);
    EXPECT_NEAR(state.coefficients.b22, cell.solution.coefficients.b22,
                1e-12 * std::abs(cell.solution.coefficients.b22));
    EXPECT_LT((state.psi_heave - cell.solution.psi_heave).norm(), 1e-12 * cell.solution.psi_heave.norm());
    EXPECT_LT(std::abs(state.offset_potentials[1].sway - cell.offset_potentials[1].sway), 1e-12);
  }
}

TEST(SectionTable, FillsAReusedStateExactlyAsAFreshOneAndKeepsItsBuffersForTheSameSection) {
  const SectionTable table = build_section_table(small_input());
  SectionState reused;
  // Below, inside and above the grid, alternating the two sections (different panel counts).
  for (double omega : {0.3, 1.7, 4.2, 7.0}) {
    for (std::size_t s : {1u, 0u}) {
      table.at(s, omega, reused);
      const SectionState fresh = table.at(s, omega);
      EXPECT_EQ(reused.omega, fresh.omega);
      EXPECT_EQ(reused.coefficients.a33, fresh.coefficients.a33);
      EXPECT_EQ(reused.coefficients.b42, fresh.coefficients.b42);
      EXPECT_EQ(reused.wave_roll, fresh.wave_roll);
      EXPECT_EQ(reused.psi_sway, fresh.psi_sway);
      EXPECT_EQ(reused.psi_heave, fresh.psi_heave);
      EXPECT_EQ(reused.psi_roll, fresh.psi_roll);
      ASSERT_EQ(reused.offset_potentials.size(), fresh.offset_potentials.size());
      for (std::size_t i = 0; i < fresh.offset_potentials.size(); ++i) {
        EXPECT_EQ(reused.offset_potentials[i].sway, fresh.offset_potentials[i].sway);
        EXPECT_EQ(reused.offset_potentials[i].heave, fresh.offset_potentials[i].heave);
        EXPECT_EQ(reused.offset_potentials[i].roll, fresh.offset_potentials[i].roll);
      }
    }
  }
  // The last fill (section 0, above the grid) holds real buffers: a refill must keep them.
  EXPECT_GT(reused.psi_heave.norm(), 0.0);
  const std::complex<double>* psi = reused.psi_heave.data();
  const ModePotentials* offsets = reused.offset_potentials.data();
  table.at(0, 2.5, reused);
  EXPECT_EQ(reused.psi_heave.data(), psi);
  EXPECT_EQ(reused.offset_potentials.data(), offsets);
}

TEST(SectionTable, KeepsNoPanelsPotentialsOrSourceStrengthsInItsCells) {
  const SectionTable table = build_section_table(small_input());
  for (std::size_t f = 0; f < 4; ++f) {
    const SectionCell& cell = table.cell(1, f);
    EXPECT_TRUE(cell.solution.panels.empty());
    EXPECT_EQ(cell.solution.psi_heave.size() + cell.solution.sigma_heave.size(), 0);
    EXPECT_TRUE(cell.offset_potentials.empty());
  }
  EXPECT_FALSE(table.panels(1).empty());
}

TEST(SectionTableBuilder, SolvesACellAgainAfterItsSectionsSolverWasFreed) {
  const SectionTableBuilder builder(small_input());
  std::vector<SectionCell> first;
  for (std::size_t f = 0; f < builder.frequency_count(); ++f) first.push_back(builder.solve_cell(0, f));
  // Every frequency of section 0 is solved: its solver is freed, and a new one gives the same cell.
  const SectionCell again = builder.solve_cell(0, 2);
  EXPECT_EQ(again.solution.coefficients.a33, first[2].solution.coefficients.a33);
  EXPECT_EQ(again.solution.psi_roll, first[2].solution.psi_roll);
}

TEST(SectionTable, UsesOneLidPerSectionPlacedForTheHighestGridFrequency) {
  const SectionTable table = build_section_table(small_input());
  EXPECT_GT(table.cell(0, 0).solution.lid_depth, 0.0);
  EXPECT_EQ(table.cell(0, 0).solution.lid_depth, table.cell(0, 3).solution.lid_depth);
}

TEST(SectionTable, ExtrapolatesBelowTheGridWithTheLowFrequencyFormsAndHoldsAboveIt) {
  const SectionTable table = build_section_table(small_input());
  const SectionCoefficients& c0 = table.cell(0, 0).solution.coefficients;
  const SectionCoefficients& c1 = table.cell(0, 1).solution.coefficients;
  const SectionState half = table.at(0, 0.5);
  constexpr double kRoundOff = 1e-12;  // the forms are evaluated in closed form
  EXPECT_NEAR(half.coefficients.b33, 0.5 * c0.b33, kRoundOff * c0.b33);               // b33 ~ omega
  EXPECT_NEAR(half.coefficients.b22, std::pow(0.5, 5) * c0.b22, kRoundOff * c0.b22);  // b22 ~ omega^5
  EXPECT_NEAR(std::abs(half.wave_heave), 0.25 * std::abs(table.cell(0, 0).solution.wave_heave), kRoundOff);
  // a33 continues linearly in ln omega with the slope between the two lowest grid frequencies (1, 2 rad/s).
  EXPECT_NEAR(half.coefficients.a33, c0.a33 - (c1.a33 - c0.a33), kRoundOff * c0.a33);
  EXPECT_GT(half.coefficients.a33, c0.a33);  // growing like ln(1/omega)
  // a22 tends linearly in omega^2 to the limit the two lowest grid frequencies (1 and 2 rad/s) give.
  EXPECT_NEAR(half.coefficients.a22, c0.a22 + (c1.a22 - c0.a22) * (0.25 - 1.0) / (4.0 - 1.0),
              kRoundOff * c0.a22);
  const SectionState high = table.at(0, 10.0);
  EXPECT_EQ(high.coefficients.a22, table.cell(0, 3).solution.coefficients.a22);
  EXPECT_THROW(table.at(0, 0.0), ModelError);
  EXPECT_THROW(table.at(0, -1.0), ModelError);
}

// A later solve on the table's panels (the pressures' diffraction problems) must use the options the
// cells were solved with: the table carries them.
TEST(SectionTable, CarriesTheOptionsItsCellsWereSolvedWith) {
  SectionTableInput input = small_input();
  const SectionTable lid = build_section_table(input);
  EXPECT_EQ(lid.solve_options().panels_per_segment, 2);
  EXPECT_EQ(lid.solve_options().irregular, IrregularFrequencyMode::lid);
  EXPECT_EQ(lid.solve_options().lid.omega_max, 5.0);  // the highest grid frequency
  const SectionSolution again = solve_section(input.contours[0], input.kinds[0], 2.0, input.density,
                                              input.gravity, lid.solve_options());
  EXPECT_EQ(again.panels.size(), lid.panels(0).size());
  EXPECT_DOUBLE_EQ(again.lid_depth,
                   lid.cell(0, 1).solution.lid_depth);  // the lid placed for 5 rad/s, not for 2
  EXPECT_NEAR(again.coefficients.a33, lid.cell(0, 1).solution.coefficients.a33,
              kSameSolve * std::abs(again.coefficients.a33));
  input.options.irregular = IrregularFrequencyMode::interpolate;
  EXPECT_EQ(build_section_table(input).solve_options().irregular, IrregularFrequencyMode::none);
}

TEST(SectionTableBuilder, RejectsInconsistentInput) {
  SectionTableInput input = small_input();
  input.omegas = {2.0, 1.0};
  EXPECT_THROW(SectionTableBuilder{input}, ModelError);
  input = small_input();
  input.kinds.pop_back();
  EXPECT_THROW(SectionTableBuilder{input}, ModelError);
  input = small_input();
  input.contours[1] = {{1.0, 0.3}, {0.0, -1.0}};
  EXPECT_THROW(SectionTableBuilder{input}, ModelError);
}

}  // namespace
}  // namespace seasweep::engine
