#include "engine/strip/surge_coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Normalised arc-length positions closer than this are one point of the merged parameter grid.
constexpr double kSameParameter = 1e-12;

// A station's contour in clockwise order (the manual's; outward normal n = (-t_z, t_y), as the
// hull panels have it), with the normalised arc length of each offset.
struct Track {
  std::size_t strip = 0;
  std::vector<Point2> points;
  std::vector<std::size_t> offsets;  // index of each point in the station's own order
  std::vector<double> t;
};

Track make_track(const Station& station, std::size_t strip) {
  Track tr;
  tr.strip = strip;
  const HalfContour& c = station.offsets;
  // Twice the signed area closed along the centreplane (through the origin if surface-piercing):
  // negative for the clockwise order.
  std::vector<Point2> polygon(c);
  if (station.kind == SectionKind::surface_piercing) polygon.push_back({0.0, 0.0});
  double twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    twice_area += a.y * b.z - b.y * a.z;
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::size_t k = twice_area < 0.0 ? i : c.size() - 1 - i;
    tr.points.push_back(c[k]);
    tr.offsets.push_back(k);
  }
  double length = 0.0;
  tr.t.push_back(0.0);
  for (std::size_t i = 1; i < tr.points.size(); ++i) {
    length += std::hypot(tr.points[i].y - tr.points[i - 1].y, tr.points[i].z - tr.points[i - 1].z);
    tr.t.push_back(length);
  }
  if (!(length > 0.0)) throw ModelError("surge surface", "a station contour has no length");
  for (double& t : tr.t) t /= length;
  return tr;
}

// A point of a station's contour at normalised arc length tau and its weights on the offsets; a
// flattened contour (an extreme station, or the contour where the section kind changes) has y = 0
// and no potential (a section of no beam).
struct Vertex {
  Point2 p;
  std::vector<OffsetWeight> weights;  // `value` only
};

Vertex vertex_at(const Track& tr, double tau, bool flattened) {
  const auto it = std::upper_bound(tr.t.begin(), tr.t.end(), tau);
  std::size_t i = it == tr.t.begin() ? 0 : static_cast<std::size_t>(it - tr.t.begin()) - 1;
  i = std::min(i, tr.t.size() - 2);
  const double span = tr.t[i + 1] - tr.t[i];
  const double f = span > 0.0 ? std::clamp((tau - tr.t[i]) / span, 0.0, 1.0) : 0.0;
  Vertex v;
  v.p = {tr.points[i].y + f * (tr.points[i + 1].y - tr.points[i].y),
         tr.points[i].z + f * (tr.points[i + 1].z - tr.points[i].z)};
  if (flattened) {
    v.p.y = 0.0;
    return v;
  }
  v.weights.push_back({tr.strip, tr.offsets[i], 1.0 - f, 0.0});
  v.weights.push_back({tr.strip, tr.offsets[i + 1], f, 0.0});
  return v;
}

struct Side {
  const Track* track;
  double x;
  bool flattened;
};

// The bilinear patches between the contours of two sides at x_a < x_b, each with 2 x 2 Gauss points.
// On r(xi, u) = (x, Y, Z), bilinear on the unit square, the outward n dS has the x component
// (Y_xi Z_u - Z_xi Y_u) dxi du for the clockwise order (docs/theory/surge.md §3).
void add_patches(const Side& a, const Side& b, std::vector<SurgeSurfacePoint>& out) {
  std::vector<double> taus = a.track->t;
  taus.insert(taus.end(), b.track->t.begin(), b.track->t.end());
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end(), [](double p, double q) { return q - p < kSameParameter; }),
             taus.end());
  const double dx = b.x - a.x;
  constexpr double kGauss[2] = {0.5 - 0.5 * kPanelGaussNode, 0.5 + 0.5 * kPanelGaussNode};
  for (std::size_t n = 0; n + 1 < taus.size(); ++n) {
    const Vertex a0 = vertex_at(*a.track, taus[n], a.flattened),
                 a1 = vertex_at(*a.track, taus[n + 1], a.flattened);
    const Vertex b0 = vertex_at(*b.track, taus[n], b.flattened),
                 b1 = vertex_at(*b.track, taus[n + 1], b.flattened);
    for (double xi : kGauss) {
      for (double u : kGauss) {
        SurgeSurfacePoint g;
        const double w00 = (1 - xi) * (1 - u), w01 = (1 - xi) * u, w10 = xi * (1 - u), w11 = xi * u;
        g.x = a.x + xi * dx;
        g.y = w00 * a0.p.y + w01 * a1.p.y + w10 * b0.p.y + w11 * b1.p.y;
        g.z = w00 * a0.p.z + w01 * a1.p.z + w10 * b0.p.z + w11 * b1.p.z;
        const double y_xi = (1 - u) * (b0.p.y - a0.p.y) + u * (b1.p.y - a1.p.y);
        const double z_xi = (1 - u) * (b0.p.z - a0.p.z) + u * (b1.p.z - a1.p.z);
        const double y_u = (1 - xi) * (a1.p.y - a0.p.y) + xi * (b1.p.y - b0.p.y);
        const double z_u = (1 - xi) * (a1.p.z - a0.p.z) + xi * (b1.p.z - b0.p.z);
        g.n1_area = 0.25 * (y_xi * z_u - z_xi * y_u);
        // psi = sum of the vertex values with the bilinear weights; d psi/dx = (psi_b - psi_a)/dx at u.
        const auto add = [&](const Vertex& v, double value, double slope) {
          for (const OffsetWeight& w : v.weights)
            g.weights.push_back({w.strip, w.offset, w.value * value, w.value * slope});
        };
        add(a0, w00, -(1 - u) / dx);
        add(a1, w01, -u / dx);
        add(b0, w10, (1 - u) / dx);
        add(b1, w11, u / dx);
        out.push_back(std::move(g));
      }
    }
  }
}

// The per-offset sums of SurgeSurface (docs/theory/surge.md §3), in the order the offsets first occur.
void sum_per_offset(SurgeSurface& surface) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> offset_index;
  std::map<double, std::vector<SurgePhaseSums>> by_x;
  for (const SurgeSurfacePoint& g : surface.points) {
    const double w = -2.0 * g.n1_area;
    std::vector<SurgePhaseSums>& group = by_x[g.x];
    for (const OffsetWeight& ow : g.weights) {
      const auto [it, added] = offset_index.try_emplace({ow.strip, ow.offset}, surface.offset_sums.size());
      if (added) surface.offset_sums.push_back({ow.strip, ow.offset});
      SurgeOffsetSums& o = surface.offset_sums[it->second];
      o.value += w * ow.value;
      o.slope += w * ow.slope;
      o.x_value += w * g.x * ow.value;
      o.x_slope += w * g.x * ow.slope;
      const auto in_group = std::find_if(group.begin(), group.end(), [&](const SurgePhaseSums& p) {
        return p.strip == ow.strip && p.offset == ow.offset;
      });
      SurgePhaseSums& p =
          in_group != group.end() ? *in_group : group.emplace_back(SurgePhaseSums{ow.strip, ow.offset});
      p.value += w * ow.value;
      p.slope += w * ow.slope;
    }
  }
  for (auto& [x, group] : by_x) {
    std::sort(group.begin(), group.end(), [](const SurgePhaseSums& a, const SurgePhaseSums& b) {
      return std::pair(a.strip, a.offset) < std::pair(b.strip, b.offset);
    });
    const std::size_t begin = surface.phase_sums.size();
    surface.phase_sums.insert(surface.phase_sums.end(), group.begin(), group.end());
    surface.phase_groups.push_back({x, begin, surface.phase_sums.size()});
  }
}

}  // namespace

SurgeSurface surge_surface(const Hull& hull, double origin_from_fp, bool transom) {
  const std::vector<Station>& stations = hull.stations();
  std::vector<Track> tracks(stations.size());
  for (std::size_t s = 0; s < hull.strips().size(); ++s) {
    const std::size_t j = hull.strips()[s].station;
    tracks[j] = make_track(stations[j], s);
  }
  const auto x_of = [&](std::size_t j) { return stations[j].x_from_fp - origin_from_fp; };
  SurgeSurface surface;
  const std::size_t last = stations.size() - 1;  // the aft extreme station
  for (std::size_t j = 0; j < last; ++j) {
    const bool a_extreme = j == 0, b_extreme = j + 1 == last;
    if (a_extreme && b_extreme) throw ModelError("surge surface", "the hull has no interior station");
    if (a_extreme) {
      add_patches({&tracks[1], x_of(0), true}, {&tracks[1], x_of(1), false}, surface.points);
    } else if (b_extreme) {
      if (!transom) add_patches({&tracks[j], x_of(j), false}, {&tracks[j], x_of(last), true}, surface.points);
    } else if (stations[j].kind == stations[j + 1].kind) {
      add_patches({&tracks[j], x_of(j), false}, {&tracks[j + 1], x_of(j + 1), false}, surface.points);
    } else {  // a surface-piercing and a submerged section: each closes onto the centreplane halfway
      const double mid = 0.5 * (x_of(j) + x_of(j + 1));
      add_patches({&tracks[j], x_of(j), false}, {&tracks[j], mid, true}, surface.points);
      add_patches({&tracks[j + 1], mid, true}, {&tracks[j + 1], x_of(j + 1), false}, surface.points);
    }
  }
  sum_per_offset(surface);
  return surface;
}

cd heave_diffraction_factor(const std::vector<Panel>& panels, const Eigen::VectorXcd& psi_heave,
                            const IncidentWave& wave) {
  const double k = wave.wavenumber, ratio = k > 0.0 ? wave.ky / k : 0.0;
  cd numerator = 0.0, denominator = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    const double c = std::cos(wave.ky * p.mid.y), s = std::sin(wave.ky * p.mid.y);
    // Both sides: the even part of -d phi_I/dn is -i omega_0 e^{kz} (c n3 - (k_y/k) s n2).
    numerator += psi_heave(static_cast<Eigen::Index>(i)) * (p.normal.z * c - ratio * p.normal.y * s) *
                 std::exp(k * p.mid.z) * p.length;
    denominator += psi_heave(static_cast<Eigen::Index>(i)) * p.normal.z * p.length;
  }
  return denominator != 0.0 ? numerator / denominator : cd(0.0);
}

cd heave_diffraction_potential_factor(const std::vector<Panel>& panels, const Eigen::VectorXcd& psi_heave,
                                      cd diffraction_heave, const IncidentWave& wave, double density) {
  cd denominator = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i)
    denominator += psi_heave(static_cast<Eigen::Index>(i)) * panels[i].normal.z * panels[i].length;
  if (denominator == 0.0) return 0.0;
  // -i omega_0 E = -i omega_0 D_3 / (2 rho omega omega_0 denominator).
  return cd(0.0, -1.0) * diffraction_heave / (2.0 * density * wave.encounter_frequency * denominator);
}

SurgeCoupling surge_coupling(const SurgeSurface& surface, const SectionTable& table,
                             const std::vector<SectionState>& sections, const IncidentWave& wave,
                             double density, double inflow_speed) {
  if (sections.size() != table.section_count())
    throw ModelError("surge surface", "one section state per strip is needed");
  // -i omega_0 E_s: the diffraction potential per unit psi_3 of each section (docs/theory/surge.md §5).
  std::vector<cd> diffraction(sections.size());
  for (std::size_t s = 0; s < sections.size(); ++s)
    diffraction[s] = cd(0.0, -wave.wave_frequency) *
                     heave_diffraction_factor(table.panels(s), sections[s].psi_heave, wave);
  return surge_coupling(surface, sections, diffraction, wave, density, inflow_speed);
}

SurgeCoupling surge_coupling(const SurgeSurface& surface, const std::vector<SectionState>& sections,
                             const std::vector<cd>& diffraction, const IncidentWave& wave, double density,
                             double inflow_speed) {
  const double omega = wave.encounter_frequency;
  if (omega == 0.0) throw NumericalError("surge_coupling: the encounter frequency is zero");
  if (diffraction.size() != sections.size())
    throw ModelError("surge surface", "one diffraction factor per strip is needed");
  const cd iw(0.0, omega);
  const double w = inflow_speed;
  // The per-point pressures of docs/theory/surge.md §4-5 summed per offset (SurgeSurface): with psi, psi_x
  // the point's potential and its x-derivative, p_3 = -rho i omega (i omega psi + W psi_x) and, with
  // p_5 = -x - W/(i omega), p_5' = -1, p_5 = -rho i omega ((-i omega x - 2 W) psi - (W x + W^2/(i omega))
  // psi_x); F_1 = sum of -2 n1 dS p over the points (every pressure is even in y).
  cd value = 0.0, slope = 0.0, x_value = 0.0, x_slope = 0.0;
  for (const SurgeOffsetSums& o : surface.offset_sums) {
    const cd v = sections[o.strip].offset_potentials[o.offset].heave;
    value += o.value * v;
    slope += o.slope * v;
    x_value += o.x_value * v;
    x_slope += o.x_slope * v;
  }
  const cd rho_iw = -density * iw;
  SurgeCoupling out;
  out.heave = rho_iw * (iw * value + w * slope);
  out.pitch = rho_iw * (-iw * x_value - 2.0 * w * value - w * x_slope - (w * w / iw) * slope);
  // p_D = -rho e^{-i k_x x} ((i omega - i W k_x) phi + W phi_x), phi = -i omega_0 E psi_3, per x.
  const cd speed_phase(0.0, omega - w * wave.kx);
  for (const SurgePhaseGroup& group : surface.phase_groups) {
    cd phi = 0.0, phi_x = 0.0;
    // The points of one x lie on one patch row: one or two strips, each a run of offsets.
    for (std::size_t i = group.begin; i < group.end;) {
      const std::size_t strip = surface.phase_sums[i].strip;
      const std::vector<ModePotentials>& potentials = sections[strip].offset_potentials;
      cd psi = 0.0, psi_x = 0.0;
      for (; i < group.end && surface.phase_sums[i].strip == strip; ++i) {
        const SurgePhaseSums& p = surface.phase_sums[i];
        psi += p.value * potentials[p.offset].heave;
        psi_x += p.slope * potentials[p.offset].heave;
      }
      phi += diffraction[strip] * psi;
      phi_x += diffraction[strip] * psi_x;
    }
    const double phase = -wave.kx * group.x;
    out.diffraction += cd(std::cos(phase), std::sin(phase)) * (speed_phase * phi + w * phi_x);
  }
  out.diffraction *= -density;
  return out;
}

}  // namespace seasweep::engine
