// The coupled surge of docs/theory/surge.md: the n1 quadrature of the hull surface, A13 and A15
// against a second discretisation, the long-wave surge limit and the effect of the `surge` switch.
#include "engine/strip/surge_coefficients.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "engine/hull/section_shape.hpp"
#include "engine/loads/section_diffraction.hpp"
#include "engine/strip/hull_section_table.hpp"
#include "tests/support/focused_grid.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// The patches reproduce the offset polygons exactly, so the closed-body identities hold to round-off.
constexpr double kIdentity = 1e-12;

// A hull from a half-breadth y = f(xi, zeta), xi = 1 - 2 x/L (+1 at the FP), zeta = depth / T.
Hull formula_hull(const std::string& name, double lpp, double beam, double draft, int stations, int offsets,
                  const std::function<double(double, double)>& half_breadth) {
  std::vector<Station> st;
  for (int i = 0; i < stations; ++i) {
    Station s;
    s.x_from_fp = lpp * i / (stations - 1);
    if (i > 0 && i < stations - 1) {
      const double xi = 1.0 - 2.0 * s.x_from_fp / lpp;
      for (int j = 0; j < offsets; ++j) {
        const double zeta = static_cast<double>(j) / (offsets - 1);
        s.offsets.push_back({j == offsets - 1 ? 0.0 : half_breadth(xi, zeta), -zeta * draft});
      }
    }
    st.push_back(s);
  }
  return Hull(name, lpp, beam, st, 1025.0);
}

// A box 100 m x 20 m x 5 m whose end quarters taper to the ends with flared (V-shaped) sections:
// the keel half-breadth falls to 0 and the waterline half-breadth to 2 m at the ends.
Hull flared_box(int stations) {
  std::vector<Station> st;
  const double lpp = 100.0, draft = 5.0;
  for (int i = 0; i < stations; ++i) {
    Station s;
    s.x_from_fp = lpp * i / (stations - 1);
    if (i > 0 && i < stations - 1) {
      const double taper = std::min(1.0, std::min(s.x_from_fp, lpp - s.x_from_fp) / (0.25 * lpp));
      const double keel = 10.0 * taper, waterline = 10.0 * (0.2 + 0.8 * taper);
      s.offsets = {{waterline, 0.0}, {0.5 * (waterline + keel), -0.5 * draft}, {keel, -draft}, {0.0, -draft}};
    }
    st.push_back(s);
  }
  return Hull("flared box", lpp, 20.0, st, 1025.0);
}

double half_area(const HalfContour& c, SectionKind kind) { return section_properties(c, kind).area / 2.0; }

// Sum of f n1 dS over both sides of the surface for an f even in y.
double both_sides(const SurgeSurface& s, const std::function<double(const SurgeSurfacePoint&)>& f) {
  double sum = 0.0;
  for (const SurgeSurfacePoint& g : s.points) sum += 2.0 * f(g) * g.n1_area;
  return sum;
}

void expect_closed_body_identities(const Hull& hull) {
  const SurgeSurface s = surge_surface(hull, 0.0, false);
  const Station& mid = hull.stations()[hull.stations().size() / 2];
  const double area = 2.0 * half_area(mid.offsets, mid.kind), draft = -mid.offsets.back().z;
  // The integral of n1 dS over the closed hull vanishes, and so does the hydrostatic surge force
  // rho g int z n1 dS (Archimedes: the buoyancy has no horizontal component).
  EXPECT_NEAR(both_sides(s, [](const auto&) { return 1.0; }) / area, 0.0, kIdentity);
  EXPECT_NEAR(both_sides(s, [](const auto& g) { return g.z; }) / (area * draft), 0.0, kIdentity);
  // Between neighbouring stations, int n1 dS = -int v_n dl dx = -(A_b - A_a): the contour integral of
  // the normal velocity is dA/dx.
  const std::vector<Station>& st = hull.stations();
  for (std::size_t j = 0; j + 1 < st.size(); ++j) {
    const double a = st[j].offsets.empty() ? 0.0 : 2.0 * half_area(st[j].offsets, st[j].kind);
    const double b = st[j + 1].offsets.empty() ? 0.0 : 2.0 * half_area(st[j + 1].offsets, st[j + 1].kind);
    const double between = both_sides(
        s, [&](const auto& g) { return g.x > st[j].x_from_fp && g.x < st[j + 1].x_from_fp ? 1.0 : 0.0; });
    EXPECT_NEAR(between, a - b, kIdentity * area) << "between stations " << j << " and " << j + 1;
  }
}

TEST(SurgeSurface, SatisfiesTheClosedBodyIdentitiesOnAWigleyHull) {
  expect_closed_body_identities(test::wigley_hull(test::WigleyParticulars{}, 21, 9, 1025.0));
}

TEST(SurgeSurface, SatisfiesTheClosedBodyIdentitiesOnABoxWithFlaredEnds) {
  expect_closed_body_identities(flared_box(21));
}

// With a transom (IEND = 1) the surface stops at the last station: the dry transom face is missing,
// so int n1 dS = -A_T, the transom area with the outward normal +x (aft).
TEST(SurgeSurface, LeavesTheTransomFaceOutWithEndTerms) {
  const Hull hull = flared_box(21);
  const SurgeSurface s = surge_surface(hull, 0.0, true);
  const Station& last = hull.stations()[hull.stations().size() - 2];
  const double transom = 2.0 * half_area(last.offsets, last.kind);
  EXPECT_NEAR(both_sides(s, [](const auto&) { return 1.0; }), -transom, kIdentity * transom);
}

// Gauss's theorem for an x-dependent pressure: -int p_I n1 dS over the closed hull is the volume
// form i k_x rho g int int e^{kz} dA e^{-i k_x x} dx of the Froude-Krylov surge force, which the
// strip model sums over its cylinders. The two quadratures differ at O((k h)^2 / 12) in the phase
// and at O(h^2) in the area, about 0.5 % at lambda/L = 1 with 41 stations.
constexpr double kFroudeKrylovQuadrature = 0.01;
TEST(SurgeSurface, GivesTheVolumeFormOfTheFroudeKrylovSurgeForce) {
  const test::WigleyParticulars w;
  const test::SolvedHull h =
      test::wigley_case(w, 41, 9, {180.0}, {0.0}, {1.0, 2.0}, 12, {}, false, ModelOptions{});
  const StripModel& m = h.prepared.model;
  for (double ratio : {1.0, 2.0}) {
    std::vector<std::string> warnings;
    const std::vector<WavelengthState> s =
        assemble_wavelengths(m, h.prepared.table, {180.0, 0.0, 50.0}, {ratio}, {}, warnings);
    const IncidentWave& wave = s[0].wave;
    cd surface = 0.0;
    for (const SurgeSurfacePoint& g : m.surge_surface.points) {
      surface -= 2.0 * g.n1_area * m.density * m.gravity * std::exp(wave.wavenumber * g.z) *
                 std::exp(cd(0.0, -wave.kx * g.x));
    }
    const cd volume = s[0].excitation.froude_krylov(0);
    EXPECT_LT(std::abs(surface - volume), kFroudeKrylovQuadrature * std::abs(volume)) << "lambda/L " << ratio;
  }
}

// A Wigley-like hull made fore-aft asymmetric, y = f_Wigley(xi, zeta) (1 + 0.3 xi), so that A13 is
// not zero at U = 0.
double asymmetric_half_breadth(double xi, double zeta) {
  return test::wigley_half_breadth(test::WigleyParticulars{}, xi, zeta) * (1.0 + 0.3 * xi);
}
double asymmetric_slope(double x, double lpp, double zeta) {  // d y / d x at fixed z, x from the FP
  constexpr double kStep = 1e-6;
  const double xi = 1.0 - 2.0 * x / lpp;
  return (asymmetric_half_breadth(xi - kStep, zeta) - asymmetric_half_breadth(xi + kStep, zeta)) /
         (2.0 * kStep) * 2.0 / lpp;
}

// At U = 0, T_1k = -rho omega^2 int int p_k psi_3 n1 dS with p_3 = 1, p_5 = -x. The second method
// takes the side y = f(x, z) of the formula, n1 dS = -f_x dz dx, with psi_3 at the 2-D panel midpoints
// and the strips' midpoint rule in x, which leaves out the half strips at the ends: its difference
// from the patches is O(h/L), largest for A15 whose lever x weights the ends.
struct CouplingPair {
  cd code13, code15, second13, second15;
};
std::vector<CouplingPair> zero_speed_coupling(int stations, int offsets, const std::vector<double>& ratios) {
  const test::WigleyParticulars w;
  const Hull hull =
      formula_hull("asymmetric", w.lpp, w.beam, w.draft, stations, offsets, asymmetric_half_breadth);
  const Buoyancy b = compute_buoyancy(hull);
  WholeShipMass mass{1025.0 * b.volume, 0.35 * w.beam, 0.25 * w.lpp, 0.25 * w.lpp, 0.0, b.zb, std::nullopt};
  ShipModel ship{"asymmetric", hull, mass, {}, {{180.0}, {0.0}, {50.0}, ratios}, {}, {}, {}};
  const std::vector<double> grid = test::focused_frequency_grid(hull, {180.0}, {0.0}, ratios, 12);
  const PreparedHull p = make_prepared_hull(
      ship, build_section_table(section_table_input(hull, grid, IrregularFrequencyMode::lid, {})));
  const StripModel& m = p.model;
  const double origin = m.hydrostatics.origin_from_fp;
  std::vector<std::string> warnings;
  const std::vector<WavelengthState> s =
      assemble_wavelengths(m, p.table, {180.0, 0.0, 50.0}, ratios, {}, warnings);
  std::vector<CouplingPair> out;
  for (const WavelengthState& st : s) {
    const double omega = st.wave.encounter_frequency;
    CouplingPair c{st.radiation(0, 2), st.radiation(0, 4), 0.0, 0.0};
    for (std::size_t k = 0; k < hull.strips().size(); ++k) {
      const Strip& strip = hull.strips()[k];
      const double x = hull.stations()[strip.station].x_from_fp;
      const std::vector<Panel>& panels = p.table.panels(k);
      cd g = 0.0;  // int psi_3 f_x dz over both sides
      for (std::size_t i = 0; i < panels.size(); ++i) {
        const double zeta = -panels[i].mid.z / w.draft;
        g += 2.0 * st.sections[k].psi_heave(static_cast<Eigen::Index>(i)) * asymmetric_slope(x, w.lpp, zeta) *
             std::abs(panels[i].end.z - panels[i].start.z);
      }
      c.second13 += m.density * omega * omega * g * strip.length();
      c.second15 -= m.density * omega * omega * g * strip.first_moment(origin);
    }
    out.push_back(c);
  }
  return out;
}

double relative(cd a, cd b) { return std::abs(a - b) / std::abs(b); }

// The difference comes from the contour: the patches carry psi_3 linearly between the offsets, the
// second method at the refined panels. It shrinks from 9 to 17 offsets (measured 1.8 -> 1.0 % for T13,
// whose fore and aft parts nearly cancel, 1.4 -> 0.3 % for T15) and is within 2 % at 17.
constexpr double kSecondMethod = 0.02;
// The asymmetry makes |T13| about a quarter of |T15| / L; a symmetric hull has T13 = 0 at U = 0.
constexpr double kVisible = 0.05;
TEST(SurgeCoupling, GivesA13AndA15AtZeroSpeedAsTheHullSlopeIntegral) {
  const std::vector<double> ratios{0.75, 1.5};
  const std::vector<CouplingPair> coarse = zero_speed_coupling(41, 9, ratios),
                                  fine = zero_speed_coupling(41, 17, ratios);
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    SCOPED_TRACE("lambda/L " + std::to_string(ratios[i]));
    EXPECT_GT(std::abs(fine[i].code13), kVisible * std::abs(fine[i].code15) / 3.0)
        << "A13 is not negligible (L = 3 m)";
    EXPECT_LT(relative(fine[i].code13, fine[i].second13), kSecondMethod);
    EXPECT_LT(relative(fine[i].code15, fine[i].second15), kSecondMethod);
    EXPECT_LT(relative(fine[i].code13, fine[i].second13), relative(coarse[i].code13, coarse[i].second13));
    EXPECT_LT(relative(fine[i].code15, fine[i].second15), relative(coarse[i].code15, coarse[i].second15));
  }
}

// Reversing the stream on a fore-aft symmetric hull mirrors it in x, which reverses surge and pitch:
// A13 and B13 are odd in U, A15 and B15 even. (Timman-Newman's A13(U) = A31(-U) itself needs A31,
// which the one-way coupling does not compute; docs/theory/surge.md §6.)
constexpr double kMirror = 1e-10;
TEST(SurgeCoupling, IsOddInTheSpeedForHeaveAndEvenForPitchOnASymmetricHull) {
  const test::SolvedHull h = test::wigley_case(test::WigleyParticulars{}, 21, 9, {180.0}, {0.3}, {1.0}, 12);
  const StripModel& m = h.prepared.model;
  std::vector<std::string> warnings;
  const std::vector<WavelengthState> s =
      assemble_wavelengths(m, h.prepared.table, {180.0, 0.3, 50.0}, {1.0}, {}, warnings);
  const double speed = s[0].speed;
  const SurgeCoupling ahead =
      surge_coupling(m.surge_surface, h.prepared.table, s[0].sections, s[0].wave, m.density, speed);
  const SurgeCoupling astern =
      surge_coupling(m.surge_surface, h.prepared.table, s[0].sections, s[0].wave, m.density, -speed);
  const double scale = std::abs(ahead.pitch) / m.lpp;
  EXPECT_GT(std::abs(ahead.heave), 1e-3 * scale) << "the speed makes T13 non-zero";
  EXPECT_NEAR(std::abs(ahead.heave + astern.heave), 0.0, kMirror * scale);
  EXPECT_NEAR(std::abs(ahead.pitch - astern.pitch), 0.0, kMirror * std::abs(ahead.pitch));
}

// The per-offset sums (docs/theory/surge.md §3) against the pressures of §4-5 evaluated at every point:
// the same sum reordered, so they agree to round-off, at speed, in oblique seas, for the old-style
// diffraction factors and for those from the sectional D_3.
constexpr double kReordered = 1e-12;
TEST(SurgeCoupling, SumsPerOffsetWhatThePointQuadratureGives) {
  const test::SolvedHull h = test::wigley_case(test::WigleyParticulars{}, 21, 9, {150.0}, {0.2}, {0.8}, 12);
  const StripModel& m = h.prepared.model;
  std::vector<std::string> warnings;
  const std::vector<WavelengthState> s =
      assemble_wavelengths(m, h.prepared.table, {150.0, 0.2, 50.0}, {0.8}, {}, warnings);
  const WavelengthState& st = s[0];
  const IncidentWave& wave = st.wave;
  const double w = st.speed;
  const cd iw(0.0, wave.encounter_frequency);
  SurgeCoupling points;
  for (const SurgeSurfacePoint& g : m.surge_surface.points) {
    cd psi = 0.0, psi_x = 0.0, phi = 0.0, phi_x = 0.0;
    for (const OffsetWeight& ow : g.weights) {
      const cd v = st.sections[ow.strip].offset_potentials[ow.offset].heave;
      const cd e =
          cd(0.0, -wave.wave_frequency) *
          heave_diffraction_factor(h.prepared.table.panels(ow.strip), st.sections[ow.strip].psi_heave, wave);
      psi += ow.value * v, psi_x += ow.slope * v, phi += ow.value * e * v, phi_x += ow.slope * e * v;
    }
    const double weight = -2.0 * g.n1_area;
    const cd lever = -g.x - w / iw;
    points.heave += weight * -m.density * iw * (iw * psi + w * psi_x);
    points.pitch += weight * -m.density * iw * ((iw * lever - w) * psi + w * lever * psi_x);
    points.diffraction += weight * -m.density * std::exp(cd(0.0, -wave.kx * g.x)) *
                          (iw * phi + w * (phi_x - cd(0.0, wave.kx) * phi));
  }
  const SurgeCoupling sums =
      surge_coupling(m.surge_surface, h.prepared.table, st.sections, wave, m.density, w);
  EXPECT_LT(std::abs(sums.heave - points.heave), kReordered * std::abs(points.heave));
  EXPECT_LT(std::abs(sums.pitch - points.pitch), kReordered * std::abs(points.pitch));
  EXPECT_LT(std::abs(sums.diffraction - points.diffraction), kReordered * std::abs(points.diffraction));
  // assemble_wavelengths takes E from the sections' D_3.
  EXPECT_LT(std::abs(st.radiation(0, 2) - points.heave), kReordered * std::abs(points.heave));
  EXPECT_LT(std::abs(st.radiation(0, 4) - points.pitch), kReordered * std::abs(points.pitch));
  EXPECT_LT(std::abs(st.excitation.diffraction(0) - points.diffraction),
            kReordered * std::abs(points.diffraction));
}

// The heave-equivalent diffraction potential -i omega_0 E psi_3 (docs/theory/surge.md §5) against the exact
// 2-D diffraction solution at the offsets (engine/loads/section_diffraction), both integrated over the same
// patches at U = 0: p_D = -rho i omega phi_D. Exact as k -> 0, so the difference must fall with the
// wavelength; in head seas it is O(k T) of the force (measured 2.3 % at lambda/L 1, 0.7 % at 2), within
// 3 % from lambda/L 1. Printed for docs/theory/surge.md.
constexpr double kHeadSeaDiffraction = 0.03;
TEST(SurgeCoupling, DiffractionForceAgreesWithTheExactTwoDimensionalSolutionInLongWaves) {
  const test::WigleyParticulars w;
  const std::vector<double> ratios{0.5, 1.0, 2.0, 4.0};
  for (double heading : {180.0, 135.0}) {
    double previous = std::numeric_limits<double>::infinity();
    const test::SolvedHull h = test::wigley_case(w, 21, 9, {heading}, {0.0}, ratios, 20);
    const StripModel& m = h.prepared.model;
    const Hull& hull = h.prepared.hull;
    std::vector<std::string> warnings;
    const std::vector<WavelengthState> s =
        assemble_wavelengths(m, h.prepared.table, {heading, 0.0, 50.0}, ratios, {}, warnings);
    for (std::size_t r = 0; r < ratios.size(); ++r) {
      const IncidentWave& wave = s[r].wave;
      std::vector<std::vector<cd>> even(hull.strips().size());
      for (std::size_t k = 0; k < hull.strips().size(); ++k) {
        const Station& st = hull.stations()[hull.strips()[k].station];
        std::vector<Point2> at = st.offsets;
        for (const Point2& q : st.offsets) at.push_back({-q.y, q.z});
        const std::vector<cd> phi = diffraction_potential(st.offsets, st.kind, wave, m.density, m.gravity,
                                                          h.prepared.table.solve_options(), at);
        for (std::size_t i = 0; i < st.offsets.size(); ++i)
          even[k].push_back(0.5 * (phi[i] + phi[st.offsets.size() + i]));
      }
      cd exact = 0.0;
      const cd iw(0.0, wave.encounter_frequency);
      for (const SurgeSurfacePoint& g : m.surge_surface.points) {
        cd phi = 0.0;
        for (const OffsetWeight& ow : g.weights) phi += ow.value * even[ow.strip][ow.offset];
        exact -= 2.0 * g.n1_area * (-m.density * iw * phi * std::exp(cd(0.0, -wave.kx * g.x)));
      }
      const cd approx = s[r].excitation.diffraction(0), fk = s[r].excitation.froude_krylov(0);
      std::printf(
          "heading %.0f lambda/L %.1f: FK %.4g, exact %.4g%+.4gi, approx %.4g%+.4gi, |diff|/|exact| %.3f, "
          "|diff|/|FK| %.3f\n",
          heading, ratios[r], std::abs(fk), exact.real(), exact.imag(), approx.real(), approx.imag(),
          std::abs(approx - exact) / std::abs(exact), std::abs(approx - exact) / std::abs(fk));
      const double difference = std::abs(approx - exact) / std::abs(exact);
      EXPECT_LT(difference, previous) << "heading " << heading << " lambda/L " << ratios[r];
      if (heading == 180.0 && ratios[r] >= 1.0) {
        EXPECT_LT(difference, kHeadSeaDiffraction) << "lambda/L " << ratios[r];
      }
      previous = difference;
    }
  }
}

// Long head waves: the ship follows the horizontal orbital motion of the surface, whose
// displacement is -i zeta_a at the origin, reduced by the surge added mass the 2-D diffraction does
// not carry: eta1 -> -i rho V / (M + A11) zeta_a, with B11 = 0 in both models (docs/theory/surge.md §7). The
// departure is O(k L) (the phase of the wave along the hull and M zG eta5): 1.9 % at lambda/L = 20,
// and it must halve with k.
constexpr double kLongRatios[2] = {20.0, 40.0};
constexpr double kWaveFollowing = 0.02;
constexpr double kFirstOrderInK = 1.8;
TEST(SurgeModels, FollowTheOrbitalMotionInLongHeadWaves) {
  const std::vector<double> ratios(std::begin(kLongRatios), std::end(kLongRatios));
  for (SurgeModel model : {SurgeModel::strip_pressure, SurgeModel::soding_uncoupled}) {
    ModelOptions options;
    options.surge = model;
    const test::SolvedHull h =
        test::wigley_case(test::WigleyParticulars{}, 21, 9, {180.0}, {0.0}, ratios, 30, {}, false, options);
    SolveOptions with_coefficients;
    with_coefficients.coefficients = true;
    const ConditionResult r = solve_condition(h.prepared, {180.0, 0.0, 50.0}, ratios, with_coefficients);
    ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
    const StripModel& m = h.prepared.model;
    double departure[2];
    for (std::size_t w = 0; w < 2; ++w) {
      const double b11_over_omega =
          r.damping[w * kDegreesOfFreedom * kDegreesOfFreedom] / r.encounter_frequency[w];
      EXPECT_EQ(b11_over_omega, 0.0);
      const cd expected =
          cd(0.0, -m.density * m.hydrostatics.volume) / cd(m.mass.mass + m.surge_added_mass, -b11_over_omega);
      const cd eta1 = r.motion[w * kDegreesOfFreedom];
      departure[w] = std::abs(eta1 - expected) / std::abs(expected);
      std::printf("surge %s lambda/L %.0f: eta1 %.4f%+.4fi, limit %.4f%+.4fi, B11/(omega M) %.4f\n",
                  model == SurgeModel::soding_uncoupled ? "soding_uncoupled" : "strip_pressure", ratios[w],
                  eta1.real(), eta1.imag(), expected.real(), expected.imag(), b11_over_omega / m.mass.mass);
    }
    EXPECT_LT(departure[0], kWaveFollowing);
    EXPECT_GT(departure[0] / departure[1], kFirstOrderInK);
  }
}

// With the centre of gravity in the waterline the surge-pitch inertia M zG vanishes, so with the
// one-way coupling heave and pitch do not feel the surge model at all, and soding_uncoupled keeps
// the surge row of the old assembly: A11 alone, no diffraction. Surge itself changes.
constexpr double kRoundOff = 1e-12;
TEST(SurgeSwitch, ChangesSurgeOnlyAndKeepsTheOldSurgeRowWhenUncoupled) {
  const test::WigleyParticulars w;
  const Hull hull = test::wigley_hull(w, 21, 9, 1025.0);
  const Buoyancy b = compute_buoyancy(hull);
  const WholeShipMass mass{1025.0 * b.volume, 0.35 * w.beam, 0.25 * w.lpp, 0.25 * w.lpp, 0.0, 0.0,
                           std::nullopt};
  const std::vector<double> ratios{0.75, 1.0, 1.25, 1.5, 2.0};
  const std::vector<double> grid = test::focused_frequency_grid(hull, {180.0}, {0.2}, ratios, 20);
  const SectionTable table =
      build_section_table(section_table_input(hull, grid, IrregularFrequencyMode::lid, {}));
  ModelOptions old_surge;
  old_surge.surge = SurgeModel::soding_uncoupled;
  const ShipModel coupled{"wigley", hull, mass, {}, {{180.0}, {0.2}, {50.0}, ratios}, {}, {}, {}};
  ShipModel uncoupled = coupled;
  uncoupled.model = old_surge;
  const PreparedHull pc = make_prepared_hull(coupled, table), pu = make_prepared_hull(uncoupled, table);
  const Condition head{180.0, 0.2, 50.0};
  const ConditionResult rc = solve_condition(pc, head, ratios), ru = solve_condition(pu, head, ratios);
  ASSERT_EQ(rc.status, ConditionStatus::ok) << rc.message;
  ASSERT_EQ(ru.status, ConditionStatus::ok) << ru.message;
  double largest_change = 0.0;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    for (int j : {2, 4}) {
      const cd c = rc.motion[i * kDegreesOfFreedom + j], u = ru.motion[i * kDegreesOfFreedom + j];
      EXPECT_LT(std::abs(c - u), kRoundOff * std::abs(u)) << "mode " << j + 1 << " lambda/L " << ratios[i];
    }
    const cd c1 = rc.motion[i * kDegreesOfFreedom], u1 = ru.motion[i * kDegreesOfFreedom];
    largest_change = std::max(largest_change, std::abs(c1 - u1) / std::abs(u1));
  }
  EXPECT_GT(largest_change, 0.05) << "the coupled surge differs visibly near the pitch resonance";

  std::vector<std::string> warnings;
  const std::vector<WavelengthState> s = assemble_wavelengths(pu.model, table, head, ratios, {}, warnings);
  for (const WavelengthState& st : s) {
    const double omega = st.wave.encounter_frequency;
    EXPECT_EQ(st.radiation(0, 0), cd(omega * omega * pu.model.surge_added_mass));
    for (int k = 1; k < 6; ++k) EXPECT_EQ(st.radiation(0, k), cd(0.0));
    EXPECT_EQ(st.excitation.diffraction(0), cd(0.0));
  }
}

}  // namespace
}  // namespace seasweep::engine
