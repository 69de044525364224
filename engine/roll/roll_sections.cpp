#include "engine/roll/roll_sections.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/errors.hpp"
#include "engine/hull/section_shape.hpp"

namespace seasweep::engine {
namespace {

// Set 25: the eddy-shape class ITS = 2 marks a parallel-midbody section whose RD is real.
constexpr int kParallelMidbodyClass = 2;
constexpr int kLowestShapeClass = 1;
constexpr int kHighestShapeClass = 4;

void check_count(std::size_t count, std::size_t strips, const char* field) {
  if (count != 0 && count != strips) {
    throw ModelError(field, "has " + std::to_string(count) + " entries; expected one per interior station (" +
                                std::to_string(strips) + ")");
  }
}

double girth(const HalfContour& c) {
  double sum = 0.0;
  for (std::size_t i = 1; i < c.size(); ++i) sum += std::hypot(c[i].y - c[i - 1].y, c[i].z - c[i - 1].z);
  return 2.0 * sum;
}

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

}  // namespace

std::vector<RollSection> roll_sections(const Hull& hull, const RollDampingInput& input) {
  const auto& strips = hull.strips();
  const std::size_t n = strips.size();
  check_count(input.eddy_shape_class.size(), n, "eddy_shape_class");
  check_count(input.bilge_radius.size(), n, "bilge_radius");
  if (input.bilge_keels) check_count(input.bilge_keel_sections.size(), n, "bilge_keel_sections");
  for (std::size_t k = 0; k < input.eddy_shape_class.size(); ++k) {
    const int its = input.eddy_shape_class[k];
    if (its < kLowestShapeClass || its > kHighestShapeClass) {
      throw ModelError("eddy_shape_class", "station " + std::to_string(k + 2) +
                                               " has ITS = " + std::to_string(its) + "; expected 1-4");
    }
  }

  std::vector<RollSection> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Station& st = hull.stations()[strips[k].station];
    RollSection& s = out[k];
    s.station = strips[k].station;
    s.x_from_fp = st.x_from_fp;
    s.strip_length = strips[k].length();
    s.surface_piercing = st.kind == SectionKind::surface_piercing;
    const SectionProperties p = section_properties(st.offsets, st.kind);
    s.area = p.area;
    s.wetted_girth = girth(st.offsets);
    s.shape.beam = 2.0 * p.half_beam;
    s.shape.draft = -p.lowest_z;
    if (s.shape.beam > 0.0 && s.shape.draft > 0.0)
      s.shape.area_coefficient = p.area / (s.shape.beam * s.shape.draft);
  }

  if (input.bilge_keels) {
    if (!input.bilge_keel_sections.empty()) {
      double keel_strips_length = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        if (input.bilge_keel_sections[k].length_on_section > 0.0) keel_strips_length += out[k].strip_length;
      }
      const double scale = input.bilge_keel_length > 0.0 && keel_strips_length > 0.0
                               ? input.bilge_keel_length / keel_strips_length
                               : 1.0;
      for (std::size_t k = 0; k < n; ++k) {
        const BilgeKeelSection& row = input.bilge_keel_sections[k];
        if (row.length_on_section <= 0.0) continue;
        out[k].keel_length = out[k].strip_length * scale;
        out[k].keel_width = row.length_on_section;
        out[k].keel_radius = std::max(0.0, row.distance_to_cg_axis);
      }
    } else if (input.bilge_keel_length > 0.0 && input.bilge_keel_width > 0.0) {
      const auto fullest = std::max_element(
          out.begin(), out.end(), [](const RollSection& a, const RollSection& b) { return a.area < b.area; });
      const double centre = fullest->x_from_fp;
      const double begin = centre - 0.5 * input.bilge_keel_length,
                   end = centre + 0.5 * input.bilge_keel_length;
      for (std::size_t k = 0; k < n; ++k) {
        out[k].keel_length = overlap(strips[k].begin_from_fp, strips[k].end_from_fp, begin, end);
        if (out[k].keel_length > 0.0) out[k].keel_width = input.bilge_keel_width;
      }
    }
  }

  for (std::size_t k = 0; k < n; ++k) {
    RollSection& s = out[k];
    if (s.shape.beam <= 0.0 || s.shape.draft <= 0.0) continue;
    const bool meaningful = input.eddy_shape_class.empty() ||
                            input.eddy_shape_class[k] == kParallelMidbodyClass || s.keel_length > 0.0;
    const double limit = std::min(s.shape.draft, 0.5 * s.shape.beam);
    if (!input.bilge_radius.empty() && meaningful && input.bilge_radius[k] > 0.0) {
      s.shape.bilge_radius = std::min(input.bilge_radius[k], limit);
    } else {
      s.shape.bilge_radius =
          ikeda_estimated_bilge_radius(s.shape.beam, s.shape.draft, s.shape.area_coefficient);
    }
  }
  return out;
}

}  // namespace seasweep::engine
