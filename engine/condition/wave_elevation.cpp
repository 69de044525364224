#include "engine/condition/wave_elevation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <tuple>

#include "engine/errors.hpp"
#include "engine/loads/hull_pressure.hpp"

namespace seasweep::engine {

using cd = std::complex<double>;

namespace {

// A strip whose station meets the waterline: its waterline offset (the offset of largest z, at z = 0).
struct WaterlineStrip {
  std::size_t strip = 0, offset = 0;
  double x = 0.0, half_breadth = 0.0;
};

std::vector<WaterlineStrip> waterline_strips(const StripModel& model, const Hull& hull) {
  std::vector<WaterlineStrip> out;
  for (std::size_t s = 0; s < hull.strips().size(); ++s) {
    const Station& st = hull.stations()[hull.strips()[s].station];
    if (st.offsets.empty()) continue;
    const auto top = std::max_element(st.offsets.begin(), st.offsets.end(),
                                      [](const Point2& a, const Point2& b) { return a.z < b.z; });
    if (std::abs(top->z) > 1e-9 * std::max(1.0, hull.lpp())) continue;  // a submerged section
    out.push_back({s, static_cast<std::size_t>(top - st.offsets.begin()),
                   st.x_from_fp - model.hydrostatics.origin_from_fp, top->y});
  }
  std::sort(out.begin(), out.end(),
            [](const WaterlineStrip& a, const WaterlineStrip& b) { return a.x < b.x; });
  return out;
}

}  // namespace

std::vector<cd> radiated_diffracted_elevation(const StripModel& model, const Hull& hull,
                                              const SectionTable& table, const WavelengthState& state,
                                              const std::vector<ShipPoint>& points) {
  const std::vector<WaterlineStrip> strips = waterline_strips(model, hull);
  if (strips.empty()) {
    throw ModelError("relative_motion_wave",
                     "the hull has no surface-piercing section, so no waterline to "
                     "take the radiated and diffracted waves at");
  }
  // The two bracketing strips and the weight of the second, per point.
  struct Bracket {
    std::size_t a = 0, b = 0;
    double weight = 0.0;
    bool port = false;
  };
  std::vector<Bracket> brackets;
  std::map<std::tuple<std::size_t, bool>, std::size_t> index;  // (waterline strip, port) -> pressure point
  std::vector<PressurePoint> at;
  const auto need = [&](std::size_t k, bool port) {
    const WaterlineStrip& w = strips[k];
    const bool mirror = port && w.half_breadth > 0.0;  // a centreplane waterline point has one side
    const auto key = std::make_tuple(k, mirror);
    if (!index.count(key)) {
      index[key] = at.size();
      at.push_back({w.strip, w.offset, mirror, w.x, mirror ? -w.half_breadth : w.half_breadth, 0.0});
    }
  };
  for (const ShipPoint& p : points) {
    Bracket b;
    b.port = p.y < 0.0;
    const auto next = std::upper_bound(strips.begin(), strips.end(), p.x,
                                       [](double x, const WaterlineStrip& w) { return x < w.x; });
    if (next == strips.begin()) {
      b.a = b.b = 0;
    } else if (next == strips.end()) {
      b.a = b.b = strips.size() - 1;
    } else {
      b.b = static_cast<std::size_t>(next - strips.begin());
      b.a = b.b - 1;
      b.weight = (p.x - strips[b.a].x) / (strips[b.b].x - strips[b.a].x);
    }
    need(b.a, b.port);
    need(b.b, b.port);
    brackets.push_back(b);
  }
  // The exact 2-D diffraction: SMP's uniform sectional pressure is a force, not a local pressure.
  const std::vector<PointPressure> p =
      hull_pressures(model, hull, table, state, at, {DiffractionPressure::strip, table.solve_options()});
  const double rho_g = model.density * model.gravity;
  const auto elevation = [&](std::size_t k, bool port) {
    const PointPressure& q = p[index.at(std::make_tuple(k, port && strips[k].half_breadth > 0.0))];
    return (q.diffraction + q.radiation) /
           rho_g;  // zeta = p / (rho g) on z = 0 (docs/theory/point-motion.md §5)
  };
  std::vector<cd> out;
  for (const Bracket& b : brackets)
    out.push_back((1.0 - b.weight) * elevation(b.a, b.port) + b.weight * elevation(b.b, b.port));
  return out;
}

}  // namespace seasweep::engine
