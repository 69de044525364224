#include "engine/loads/hull_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "engine/errors.hpp"
#include "engine/hull/section_shape.hpp"
#include "engine/loads/section_diffraction.hpp"
#include "engine/loads/sectional_excitation.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// The 2-D potentials per unit velocity and the diffraction potential at one point of a station,
// on the side of the point (port values already mirrored).
struct StationPotentials {
  cd sway, heave, roll, diffraction;
};
StationPotentials operator-(const StationPotentials& a, const StationPotentials& b) {
  return {a.sway - b.sway, a.heave - b.heave, a.roll - b.roll, a.diffraction - b.diffraction};
}
StationPotentials operator*(const StationPotentials& p, double f) {
  return {p.sway * f, p.heave * f, p.roll * f, p.diffraction * f};
}

// The value at relative position t in [0, 1] of the point index of a station with `count`
// offsets: the n-th offset when the counts agree, linear in the index otherwise.
template <class Value>
StationPotentials at_relative_index(std::size_t count, double t, Value value) {
  const double u = t * static_cast<double>(count - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(std::floor(u)), count - 1);
  if (i + 1 >= count) return value(count - 1);
  const double f = u - static_cast<double>(i);
  const StationPotentials a = value(i), b = value(i + 1);
  return {a.sway * (1.0 - f) + b.sway * f, a.heave * (1.0 - f) + b.heave * f, a.roll * (1.0 - f) + b.roll * f,
          a.diffraction * (1.0 - f) + b.diffraction * f};
}

// The relative position in [0, 1] of the i-th of `count` offsets.
double relative_position(std::size_t i, std::size_t count) {
  return count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.0;
}

// int f n_3 dl along the starboard offset polygon, f linear between the offsets (n_3 dl = dy up to
// the sign, which cancels in the ratios it is used for).
template <class Value>
cd polygon_vertical_integral(const HalfContour& contour, Value f) {
  cd sum = 0.0;
  for (std::size_t i = 0; i + 1 < contour.size(); ++i)
    sum += 0.5 * (f(i) + f(i + 1)) * (contour[i + 1].y - contour[i].y);
  return sum;
}

}  // namespace

std::vector<PressurePoint> pressure_points(const StripModel& model, const Hull& hull,
                                           const std::vector<int>& sections) {
  const std::size_t ns = hull.strips().size();
  std::vector<PressurePoint> out;
  std::vector<bool> seen(ns, false);
  for (int section : sections) {
    if (section < 1 || static_cast<std::size_t>(section) > ns) {
      throw ModelError("pressure_sections", "section " + std::to_string(section) +
                                                " is not one of the sections 1.." + std::to_string(ns));
    }
    const std::size_t s = static_cast<std::size_t>(section - 1);
    if (seen[s])
      throw ModelError("pressure_sections", "section " + std::to_string(section) + " is given twice");
    seen[s] = true;
    const Station& st = hull.stations()[hull.strips()[s].station];
    const double x = st.x_from_fp - model.hydrostatics.origin_from_fp;
    for (bool port : {false, true}) {
      for (std::size_t i = 0; i < st.offsets.size(); ++i) {
        const Point2 p = st.offsets[i];
        if (port && !(p.y > 0.0)) continue;
        out.push_back({s, i, port, x, port ? -p.y : p.y, p.z});
      }
    }
  }
  return out;
}

std::vector<PointPressure> hull_pressures(const StripModel& model, const Hull& hull,
                                          const SectionTable& table, const WavelengthState& state,
                                          const std::vector<PressurePoint>& points,
                                          const PressureOptions& options) {
  if (!state.computed) {
    const cd nan(std::nan(""), std::nan(""));
    return std::vector<PointPressure>(points.size(), PointPressure{nan, nan, nan, nan});
  }
  const std::vector<Strip>& strips = hull.strips();
  const std::size_t ns = strips.size();
  if (state.sections.size() != ns) throw ModelError("section states", "one per strip is needed");
  const double rho = model.density, g = model.gravity, origin = model.hydrostatics.origin_from_fp;
  const double omega = state.wave.encounter_frequency, inflow = state.speed;  // W_x = +V (P-frame)
  const cd iw(0.0, omega), speed_term = inflow / iw;
  const IncidentWave& wave = state.wave;
  const Vector6cd& eta = state.eta;
  const bool strip_diffraction = options.diffraction == DiffractionPressure::strip;
  const auto station_x = [&](std::size_t station) { return hull.stations()[station].x_from_fp - origin; };
  const auto wave_phase = [&](double x) { return std::exp(cd(0.0, -wave.kx * x)); };

  // Diffraction potentials at the starboard offsets and then at their mirror images, per strip.
  std::map<std::size_t, std::vector<cd>> diffraction;
  const auto diffraction_of = [&](std::size_t s) -> const std::vector<cd>& {
    auto it = diffraction.find(s);
    if (it == diffraction.end()) {
      const Station& st = hull.stations()[strips[s].station];
      std::vector<Point2> at = st.offsets;
      for (const Point2& p : st.offsets) at.push_back({-p.y, p.z});
      it = diffraction
               .emplace(s, diffraction_potential(st.offsets, st.kind, wave, rho, g, options.close_fit, at))
               .first;
    }
    return it->second;
  };

  // Potentials at the relative point position t of the station of strip s, on one side; the
  // diffraction potential with its phase exp(-i k_x x) (docs/theory/strip-theory.md §4).
  const auto potentials = [&](std::size_t s, double t, bool port) {
    const std::vector<ModePotentials>& offs = state.sections[s].offset_potentials;
    const double eps = port ? -1.0 : 1.0;  // psi(-y, z) = eps psi(y, z): +1 heave, -1 sway and roll
    const std::vector<cd>* d = strip_diffraction ? &diffraction_of(s) : nullptr;
    const cd phase = wave_phase(station_x(strips[s].station));
    return at_relative_index(offs.size(), t, [&](std::size_t i) {
      const cd dif = d ? (*d)[port ? offs.size() + i : i] * phase : cd(0.0);
      return StationPotentials{eps * offs[i].sway, offs[i].heave, eps * offs[i].roll, dif};
    });
  };

  // Uniform option: p_D = f^D_3 / B per section (docs/theory/pressure.md §2.3, option 1).
  std::vector<cd> d3;  // D_3 / (i w) at the station of each strip, with its phase
  if (!strip_diffraction) {
    const std::vector<SectionalExcitation> e = sectional_excitation(table, state.sections, wave, rho, g);
    for (std::size_t s = 0; s < ns; ++s)
      d3.push_back(e[s].diffraction_heave * wave_phase(station_x(strips[s].station)) / iw);
  }

  // The station values forward and aft of strip s at the relative point position t, for the
  // central differences. A strip at a free end owns the whole jump to zero at its end, as in the
  // strip model's dG/dx (the end station carries no section and no strip): the value beyond it is
  // minus its own, so the differences telescope over the hull to the strip model's end jumps.
  // Across the transom the strip's own section continues (no jump; the transom term is the jump).
  const auto neighbours = [&](std::size_t s, double t, bool port, const auto& value) {
    const auto here = value(s, t, port);
    auto fwd = s > 0 ? value(s - 1, t, port) : here * -1.0;
    auto aft = s + 1 < ns ? value(s + 1, t, port) : here * -1.0;
    if (model.transom_strip && *model.transom_strip == s) aft = here;
    return std::pair{fwd, aft};
  };
  const auto heave_potential = [&](std::size_t s, double t, bool) {
    const std::vector<ModePotentials>& offs = state.sections[s].offset_potentials;
    const auto value = [&](std::size_t i) { return StationPotentials{0.0, offs[i].heave, 0.0, 0.0}; };
    return at_relative_index(offs.size(), t, value).heave;
  };

  // docs/theory/sea-loads.md §3: f^H_3 = i w G_3 + W dG_3/dx, d/dx of the section integral of psi_3.
  // The difference along the n-th offsets misses the change of the contour itself (about half of
  // dG_3/dx on a Wigley hull), so the derivative of psi_3 gets lambda psi_3, lambda chosen so that
  // the polygon integral of the pressure is the central difference of the polygon integral of
  // psi_3, for any section shape (lambda = d ln B/dx for sections similar in y; docs/theory/pressure.md §5).
  // psi_3 acts on the vertical force only, so this one condition fixes lambda; zero for a strip whose
  // integral vanishes.
  std::map<std::size_t, cd> heave_stretch;  // lambda (1/m) per strip with pressure points
  for (const PressurePoint& pt : points) {
    const std::size_t s = pt.strip;
    if (heave_stretch.count(s)) continue;
    const std::size_t station = strips.at(s).station;
    const HalfContour& c = hull.stations()[station].offsets;
    const auto own = [&](std::size_t k, double, bool) {  // int psi_3 n_3 dl on strip k's own offsets
      const HalfContour& ck = hull.stations()[strips[k].station].offsets;
      return polygon_vertical_integral(
          ck, [&](std::size_t i) { return heave_potential(k, relative_position(i, ck.size()), false); });
    };
    const cd here = own(s, 0.0, false);
    const auto [fwd, aft] = neighbours(s, 0.0, false, own);
    const cd along = polygon_vertical_integral(c, [&](std::size_t i) {
      const auto [f, a] = neighbours(s, relative_position(i, c.size()), false, heave_potential);
      return a - f;
    });
    const double dx = station_x(station + 1) - station_x(station - 1);
    heave_stretch[s] = here != cd(0.0) ? (aft - fwd - along) / (here * dx) : cd(0.0);
  }

  std::vector<PointPressure> out;
  out.reserve(points.size());
  for (const PressurePoint& pt : points) {
    const std::size_t s = pt.strip, station = strips.at(s).station;
    const Station& st = hull.stations()[station];
    const double t = relative_position(pt.offset, st.offsets.size());
    const double x = station_x(station), x_fwd = station_x(station - 1), x_aft = station_x(station + 1);
    const bool transom = model.transom_strip && *model.transom_strip == s;
    // Central differences between the neighbouring stations; the diffraction potential continued
    // across the transom keeps its phase.
    const StationPotentials here = potentials(s, t, pt.port);
    auto [fwd, aft] = neighbours(s, t, pt.port, potentials);
    if (transom) aft.diffraction *= wave_phase(x_aft - x);
    StationPotentials dx = (aft - fwd) * (1.0 / (x_aft - x_fwd));
    dx.heave += heave_stretch.at(s) * here.heave;

    PointPressure p;
    // docs/theory/pressure.md §2.1: the incident wave and the hydrostatic part due to the motion.
    p.incident =
        rho * g * std::exp(wave.wavenumber * pt.z) * std::exp(cd(0.0, -(wave.kx * pt.x + wave.ky * pt.y)));
    p.hydrostatic = -rho * g * (eta(2) + pt.y * eta(3) - pt.x * eta(4));
    // docs/theory/pressure.md §2.2: p_k = -rho [(i w p_k + W p_k') phi0_J + W p_k d(phi0_J)/dx], phi0 = i w
    // psi, p5 = -x - W/(i w), p6 = x + W/(i w).
    const auto mode = [&](cd pk, double dpk, cd psi, cd dpsi) {
      return -rho * ((iw * pk + inflow * dpk) * iw * psi + inflow * pk * iw * dpsi);
    };
    const cd p5 = -x - speed_term, p6 = x + speed_term;
    p.radiation = mode(1.0, 0.0, here.sway, dx.sway) * eta(1) +
                  mode(1.0, 0.0, here.heave, dx.heave) * eta(2) +
                  mode(1.0, 0.0, here.roll, dx.roll) * eta(3) +
                  mode(p5, -1.0, here.heave, dx.heave) * eta(4) + mode(p6, 1.0, here.sway, dx.sway) * eta(5);
    if (strip_diffraction) {
      p.diffraction =
          -rho * (iw * here.diffraction + inflow * dx.diffraction);  // p = -rho (i w + W d/dx) phi_D
    } else {
      const double beam = 2.0 * section_properties(st.offsets, st.kind).half_beam;
      const cd d_fwd = s > 0 ? d3[s - 1] : -d3[s];
      const cd d_aft = transom ? d3[s] * wave_phase(x_aft - x) : (s + 1 < ns ? d3[s + 1] : -d3[s]);
      const cd force =
          iw * d3[s] + inflow * (d_aft - d_fwd) / (x_aft - x_fwd);  // f^D_3 = D_3 + W d(D_3/(i w))/dx
      p.diffraction = beam > 0.0 ? force / beam : cd(0.0);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace seasweep::engine
