#pragma once
// Hulls with sectional mass data for the sea-load tests: a box barge and Wigley, with masses equal
// to the displaced water of each strip (rho A_i l_i at the station, at the section's centroid, with
// the radii of gyration of the section's area), and their solved wavelength states.
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "engine/condition/prepared_hull.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "engine/hull/section_shape.hpp"
#include "engine/loads/sectional_excitation.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "engine/strip/hull_section_table.hpp"
#include "engine/strip/wavelength_state.hpp"
#include "tests/support/focused_grid.hpp"
#include "tests/support/sample_hulls.hpp"

namespace seasweep::test {

inline engine::Hull box_barge_hull(double lpp, double beam, double draft, int stations,
                                   double density = 1025.0) {
  std::vector<engine::Station> st;
  for (int i = 0; i < stations; ++i) {
    engine::Station s;
    s.x_from_fp = lpp * i / (stations - 1);
    if (i > 0 && i < stations - 1) s.offsets = {{0.5 * beam, 0.0}, {0.5 * beam, -draft}, {0.0, -draft}};
    st.push_back(s);
  }
  return engine::Hull("box barge", lpp, beam, st, density);
}

// Second moments of the full section about its centroid from the starboard polygon closed along
// the centreplane and the waterline: <y^2> and <(z - z_c)^2> per unit area.
struct SectionSpread {
  double y2 = 0.0, z2 = 0.0;
};
inline SectionSpread section_spread(const engine::HalfContour& c, double centroid_z) {
  std::vector<engine::Point2> poly = c;
  poly.push_back({0.0, 0.0});  // up the centreplane to O, then along the waterline to the first point
  double area = 0.0, iy = 0.0, iz = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const engine::Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double cross = a.y * b.z - b.y * a.z;
    area += 0.5 * cross;
    iy += cross * (a.y * a.y + a.y * b.y + b.y * b.y) / 12.0;
    iz += cross * (a.z * a.z + a.z * b.z + b.z * b.z) / 12.0;
  }
  return {iy / area, iz / area - centroid_z * centroid_z};
}

// rho A_i l_i at each interior station, at the centroid of its section, with its area's radii.
// `scale(i)` multiplies the mass of interior station i (1-based) to make deliberately wrong data.
template <class Scale>
std::vector<engine::SectionMass> displacement_masses(const engine::Hull& hull, Scale scale) {
  std::vector<engine::SectionMass> out;
  for (const engine::Strip& s : hull.strips()) {
    const engine::Station& st = hull.stations()[s.station];
    const engine::SectionProperties p = engine::section_properties(st.offsets, st.kind);
    const SectionSpread spread = section_spread(st.offsets, p.centroid_z);
    out.push_back({hull.water_density() * p.area * s.length() * scale(s.station), st.x_from_fp,
                   std::sqrt(spread.y2), p.centroid_z, std::sqrt(spread.y2 + spread.z2)});
  }
  return out;
}
inline std::vector<engine::SectionMass> displacement_masses(const engine::Hull& hull) {
  return displacement_masses(hull, [](std::size_t) { return 1.0; });
}

struct LoadsCase {
  engine::ShipModel ship;
  engine::PreparedHull prepared;
  std::vector<engine::SectionMass> masses;
};

inline LoadsCase loads_case(engine::Hull hull, std::vector<engine::SectionMass> masses,
                            const std::vector<double>& headings, const std::vector<double>& froude_numbers,
                            const std::vector<double>& ratios, int frequencies, bool end_terms,
                            engine::ModelOptions model = {}) {
  engine::AnalysisOptions analysis;
  analysis.loads = true;
  analysis.end_terms = end_terms;
  analysis.transom_section = static_cast<int>(hull.strips().size());
  const engine::Hull copy = hull;
  engine::ShipModel ship{"loads",  std::move(hull), masses, {}, {headings, froude_numbers, {50.0}, ratios},
                         analysis, model,           {}};
  std::vector<double> grid = focused_frequency_grid(copy, headings, froude_numbers, ratios, frequencies);
  engine::SectionTable table = engine::build_section_table(
      engine::section_table_input(copy, grid, engine::IrregularFrequencyMode::lid));
  engine::PreparedHull prepared = engine::make_prepared_hull(ship, std::move(table));
  return {std::move(ship), std::move(prepared), std::move(masses)};
}

// The states of one condition with both systems solved; `viscous_total` (N m s) is split over the
// strips deliberately unevenly (length times 1, 2, 3, ...): any split that sums to it closes.
inline std::vector<engine::WavelengthState> solved_states(const engine::PreparedHull& p,
                                                          const engine::Condition& condition,
                                                          const std::vector<double>& ratios,
                                                          double viscous_total = 0.0) {
  std::vector<std::string> warnings;
  std::vector<engine::WavelengthState> states =
      engine::assemble_wavelengths(p.model, p.table, condition, ratios, {}, warnings);
  std::vector<double> split;
  double sum = 0.0;
  for (std::size_t s = 0; s < p.model.spans.size(); ++s) {
    split.push_back(p.model.spans[s].length() * (1.0 + static_cast<double>(s % 3)));
    sum += split.back();
  }
  for (double& v : split) v *= viscous_total / sum;
  for (engine::WavelengthState& s : states) {
    if (!s.computed) continue;
    engine::solve_vertical(s);
    if (viscous_total > 0.0) s.viscous_roll_damping_per_strip = split;
    engine::solve_lateral(s, viscous_total);
  }
  return states;
}

// The whole-ship moment about the waterline of the longitudinal forces the equations of motion carry
// and STF's V5 (STF70 eq. 68) leaves out (docs/theory/sea-loads.md §7): the slice inertia z m u1 (M15 = M zG
// and the m z^2 of I55) minus the pitch moment int z dF_x of the Froude-Krylov surge pressure where F5 has it
// (the model switch surge_pressure_pitch_moment), computed here from the masses and the sectional
// excitation, not by the loads.
inline std::complex<double> longitudinal_force_moment(const LoadsCase& c, const engine::WavelengthState& s) {
  const engine::StripModel& m = c.prepared.model;
  const double w2 = s.wave.encounter_frequency * s.wave.encounter_frequency;
  std::complex<double> sum = 0.0;
  for (const engine::SectionMass& p : c.masses) sum += p.z * p.mass * -w2 * (s.eta(0) + p.z * s.eta(4));
  const std::vector<engine::SectionalExcitation> e =
      engine::sectional_excitation(c.prepared.table, s.sections, s.wave, m.density, m.gravity);
  if (!m.options.surge_pressure_pitch_moment) return sum;
  for (std::size_t k = 0; k < e.size(); ++k)
    sum -= e[k].froude_krylov_pitch_surge * engine::wave_phase_integrals(m.spans[k], s.wave.kx).e0;
  return sum;
}

// The loads with that moment added back to the aft-end V5: what must vanish there.
inline engine::SectionalLoads closing(engine::SectionalLoads loads, const LoadsCase& c,
                                      const engine::WavelengthState& s) {
  loads.aft_end(engine::kVerticalBending) += longitudinal_force_moment(c, s);
  return loads;
}

}  // namespace seasweep::test
