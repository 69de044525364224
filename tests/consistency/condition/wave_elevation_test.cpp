// The radiated and diffracted waves beside a point (docs/theory/point-motion.md §5): the pressure
// over rho g is the elevation in the incident wave's own convention, a restrained wall-sided body
// in short beam waves has the standing wave of a vertical wall on its weather side and calm water on
// its lee side, and at zero speed the strip waves vanish with the wave in long waves. At speed they
// do not (0.06 of the wave at Wigley I's bow at Fn 0.3 from lambda/L 10 to 40), so the switch is
// refused there.
#include "engine/condition/wave_elevation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "engine/condition/prepared_hull.hpp"
#include "engine/condition/solve_condition.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "engine/strip/hull_section_table.hpp"
#include "tests/support/focused_grid.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// A box 100 m x 10 m x 5 m: in beam seas every strip is the 2-D rectangle.
constexpr double kLength = 100.0, kBeam = 10.0, kDraft = 5.0;
// lambda = 6 m: k T = 5.2, so the transmission under the keel is O(e^{-k T}) and the rectangle
// reflects the wave whole; the weather wall then carries the standing wave, |zeta| = 2.
constexpr double kShortRatio = 0.06;
// The 2-D diffraction solve resolves that wavelength with about 25 panels; 3 % bounds its error.
constexpr double kStandingWaveTolerance = 0.03;
// What passes under a draft of k T = 5.2 (e^{-5.2} = 0.6 %) and the discretisation error above.
constexpr double kLeeTolerance = 0.05;
// The pressure's incident part and the elevation are the same exponential: round-off only.
constexpr double kConventionTolerance = 1e-12;

Hull box_hull() {
  std::vector<Station> st;
  const int stations = 11;
  for (int i = 0; i < stations; ++i) {
    Station s;
    s.x_from_fp = kLength * i / (stations - 1);
    if (i > 0 && i < stations - 1) {
      s.offsets = {{0.5 * kBeam, 0.0},
                   {0.5 * kBeam, -0.5 * kDraft},
                   {0.5 * kBeam, -kDraft},
                   {0.25 * kBeam, -kDraft},
                   {0.0, -kDraft}};
    }
    st.push_back(s);
  }
  return Hull("box", kLength, kBeam, st, 1025.0);
}

struct Box {
  ShipModel ship;
  PreparedHull prepared;
};

const Box& box() {
  static const Box b = [] {
    const Hull hull = box_hull();
    const Buoyancy buoyancy = compute_buoyancy(hull);
    WholeShipMass mass{1025.0 * buoyancy.volume,
                       0.35 * kBeam,
                       0.25 * kLength,
                       0.25 * kLength,
                       0.0,
                       buoyancy.zb,
                       std::nullopt};
    ShipModel ship{"box", hull, mass, {}, {{90.0}, {0.0}, {50.0}, {kShortRatio}}, {}, {}, {}};
    const std::vector<double> grid = test::focused_frequency_grid(hull, {90.0}, {0.0}, {kShortRatio}, 12);
    SectionTable table =
        build_section_table(section_table_input(hull, grid, IrregularFrequencyMode::lid, {}));
    PreparedHull prepared = make_prepared_hull(ship, std::move(table));
    return Box{std::move(ship), std::move(prepared)};
  }();
  return b;
}

WavelengthState beam_sea_state() {
  std::vector<std::string> warnings;
  const PreparedHull& h = box().prepared;
  return assemble_wavelengths(h.model, h.table, {90.0, 0.0, 50.0}, {kShortRatio}, {}, warnings).at(0);
}

TEST(WaveElevation, IsThePressureOverRhoGInTheIncidentWavesConvention) {
  const PreparedHull& h = box().prepared;
  const WavelengthState s = beam_sea_state();
  const std::vector<PressurePoint> at = {{4, 0, false, 5.0, 0.5 * kBeam, 0.0},
                                         {4, 0, true, 5.0, -0.5 * kBeam, 0.0}};
  const std::vector<PointPressure> p =
      hull_pressures(h.model, h.hull, h.table, s, at, {DiffractionPressure::strip, h.table.solve_options()});
  for (std::size_t i = 0; i < at.size(); ++i) {
    const cd expected = incident_elevation(s.wave, at[i].x, at[i].y);
    EXPECT_LT(std::abs(p[i].incident / (h.model.density * h.model.gravity) - expected), kConventionTolerance)
        << "y = " << at[i].y;
  }
}

TEST(WaveElevation, ARestrainedWallSidedBodyReflectsShortBeamWavesIntoAStandingWave) {
  const PreparedHull& h = box().prepared;
  WavelengthState s = beam_sea_state();
  s.eta.setZero();  // restrained: the diffracted wave alone
  const double weather_y = s.wave.ky > 0.0 ? -0.5 * kBeam : 0.5 * kBeam;  // e^{-i k_y y} travels to +y
  const std::vector<ShipPoint> points = {{0.0, weather_y, 0.0}, {0.0, -weather_y, 0.0}};
  const std::vector<cd> z = radiated_diffracted_elevation(h.model, h.hull, h.table, s, points);
  const double weather = std::abs(incident_elevation(s.wave, 0.0, weather_y) + z[0]);
  const double lee = std::abs(incident_elevation(s.wave, 0.0, -weather_y) + z[1]);
  EXPECT_NEAR(weather, 2.0, 2.0 * kStandingWaveTolerance);
  EXPECT_LT(lee, kLeeTolerance);
}

TEST(WaveElevation, TheStripWavesVanishInLongWavesAndTheSwitchAddsThem) {
  ModelOptions model;
  model.relative_motion_wave = RelativeMotionWave::incident_radiated_diffracted;
  const std::vector<double> ratios{10.0, 20.0, 40.0};
  test::SolvedHull with = test::wigley_case({}, 21, 9, {180.0, 120.0}, {0.0}, ratios, 30, {}, false, model);
  test::SolvedHull without = test::wigley_case({}, 21, 9, {180.0, 120.0}, {0.0}, ratios);
  // A bow point on the deck edge and a centreline point at midship.
  const std::vector<PreparedPoint> points = {{{-1.2, 0.06, 0.1}, false, true},
                                             {{0.0, 0.0, 0.1}, false, true}};
  with.prepared.points = without.prepared.points = points;
  for (double heading : {180.0, 120.0}) {
    for (double fn : {0.0}) {
      const ConditionResult a = solve_condition(with.prepared, {heading, fn, 50.0}, ratios);
      const ConditionResult b = solve_condition(without.prepared, {heading, fn, 50.0}, ratios);
      ASSERT_EQ(a.status, ConditionStatus::ok) << a.message;
      for (std::size_t p = 0; p < points.size(); ++p) {
        double previous = 0.0;
        for (std::size_t w = 0; w < ratios.size(); ++w) {
          const double strip_waves =
              std::abs(a.relative_motion[w * points.size() + p] - b.relative_motion[w * points.size() + p]);
          const std::string where = "heading " + std::to_string(heading) + ", Fn " + std::to_string(fn) +
                                    ", point " + std::to_string(p) + ", lambda/L " +
                                    std::to_string(ratios[w]);
          // The waves a slender hull makes are O(k B) of the wave: 0.1 at lambda/L 10 for B/L 0.1.
          EXPECT_GT(strip_waves, 0.0) << where;
          EXPECT_LT(strip_waves, 2.0 * std::numbers::pi / ratios[w] * 0.1 * 3.0) << where;
          // ... and fall at least like k as the wave lengthens.
          if (w > 0) {
            EXPECT_LT(strip_waves, 0.75 * previous) << where;
          }
          previous = strip_waves;
        }
      }
    }
  }
}

TEST(WaveElevation, TheSwitchIsRefusedAtSpeedWithAStatus) {
  ModelOptions model;
  model.relative_motion_wave = RelativeMotionWave::incident_radiated_diffracted;
  test::SolvedHull with = test::wigley_case({}, 21, 9, {180.0}, {0.3}, {1.0}, 12, {}, false, model);
  with.prepared.points = {{{-1.2, 0.06, 0.1}, false, true}};
  const ConditionResult r = solve_condition(with.prepared, {180.0, 0.3, 50.0}, {1.0});
  EXPECT_EQ(r.status, ConditionStatus::invalid_input);
  EXPECT_NE(r.message.find("Fn 0 only"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace seasweep::engine
