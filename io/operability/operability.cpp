#include "io/operability/operability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "engine/condition/point_motion.hpp"
#include "io/errors.hpp"
#include "io/store/reader.hpp"

namespace seasweep::io {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Ochi's threshold velocity 12 ft/s for a 520 ft ship, Froude-scaled: 0.093 sqrt(g Lpp)
// (docs/theory/operability.md §4).
constexpr double kOchiThresholdCoefficient = 0.093;

double attribute(const HullInfo& hull, const std::string& name, const std::string& store_path) {
  for (const NumericAttribute& a : hull.attributes)
    if (a.name == name) return a.value;
  throw ConfigError(store_path + ": hull '" + hull.name + "' has no '" + name + "' attribute");
}

const CriteriaPoint* find_point(const Criteria& c, const std::string& name) {
  for (const CriteriaPoint& p : c.points)
    if (p.name == name) return &p;
  return nullptr;
}

bool needs_relative_motion(CriterionQuantity q) {
  return q == CriterionQuantity::slamming_probability || q == CriterionQuantity::deck_wetness_probability ||
         q == CriterionQuantity::slamming_per_hour || q == CriterionQuantity::deck_wetness_per_hour;
}

// A criterion's point: from the criteria file (`stored` empty), or, for `stored_point`, the hull's
// stored point of that name, whose point_motion or relative_motion the evaluation reads.
struct CriterionPoint {
  CriteriaPoint input;   // metres, the hull file's frame (z for the slamming and deck-wetness checks)
  engine::ShipPoint at;  // program frame
  std::optional<std::size_t> stored;
};

CriterionPoint resolve_point(const Criteria& criteria, const Criterion& k, const HullInfo& hull, double lpp,
                             double beam, double draft, double origin) {
  CriterionPoint out;
  if (k.point.empty()) return out;
  if (!k.stored) {
    const CriteriaPoint* p = find_point(criteria, k.point);
    if (p == nullptr)
      throw ConfigError(criteria.file + ": criterion point \"" + k.point +
                        "\" is not one of the file's [[points]]");
    out.input = p->resolved(lpp, beam, draft);
    out.at = {out.input.x_from_fp - origin, out.input.y, out.input.z};
    return out;
  }
  const auto it = std::find(hull.point_name.begin(), hull.point_name.end(), k.point);
  if (it == hull.point_name.end()) {
    std::string names;
    for (const std::string& n : hull.point_name) names += (names.empty() ? "" : ", ") + n;
    throw ConfigError(criteria.file + ": criterion " + k.label() + ": stored_point \"" + k.point +
                      "\" is not a point stored for hull '" + hull.name +
                      "' (stored: " + (names.empty() ? "none" : names) + ")");
  }
  const std::size_t i = static_cast<std::size_t>(it - hull.point_name.begin());
  const std::string role = needs_relative_motion(k.quantity) ? "relative" : "motion";
  if (hull.point_roles[i].find(role) == std::string::npos) {
    throw ConfigError(criteria.file + ": criterion " + k.label() + " needs the stored point's " + role +
                      " role, but hull '" + hull.name + "' stores \"" + k.point + "\" with roles \"" +
                      hull.point_roles[i] + "\"");
  }
  out.stored = i;
  out.at = {hull.point_x[i], hull.point_y[i], hull.point_z[i]};
  out.input.name = k.point;
  out.input.x_from_fp = hull.point_x[i] + origin;
  out.input.y = hull.point_y[i];
  out.input.z = hull.point_z[i];
  return out;
}

// |H|^2 of a criterion's response per wavelength for one stored condition; `mirrored`: the port
// image of the heading, whose response at (x, y) is the stored one at (x, -y) by symmetry.
// A stored point is read from point_motion or relative_motion, except for a mirrored heading at a
// point off the centreplane, whose image (x, -y) is not stored: there the kinematics of
// docs/theory/point-motion.md are evaluated from the stored motions, which is what point_motion holds, with
// the incident wave that relative_motion holds (its relative_motion_wave attribute).
std::vector<double> transfer_squared(const StoredCondition& sc, const Criterion& k,
                                     const CriterionPoint& point, bool mirrored, double gravity) {
  const std::size_t nw = sc.wave_frequency.size();
  std::vector<double> out(nw);
  engine::ShipPoint p = point.at;
  if (mirrored) p.y = -p.y;
  if (point.stored && (!mirrored || p.y == 0.0)) {
    const std::size_t np = sc.relative_motion.size() / std::max<std::size_t>(1, nw), i = *point.stored;
    const int c = k.quantity == CriterionQuantity::rms_vertical_acceleration_g ? 2 : 1;
    for (std::size_t w = 0; w < nw; ++w) {
      out[w] =
          needs_relative_motion(k.quantity)
              ? std::norm(sc.relative_motion[w * np + i])
              : std::norm(sc.point_motion[(w * np + i) * engine::kPointMotionComponents + 6 + c] / gravity);
    }
    return out;
  }
  const double mu = sc.condition.heading_deg * std::numbers::pi / 180.0;
  for (std::size_t w = 0; w < nw; ++w) {
    engine::Vector6cd stored;
    for (int j = 0; j < 6; ++j) stored(j) = sc.motion[w * 6 + static_cast<std::size_t>(j)];
    const double kw = sc.wavenumber[w];
    const engine::Vector6cd eta = engine::motions_from_stored(stored, kw);
    switch (k.quantity) {
      case CriterionQuantity::rms_roll_deg:
        out[w] = std::norm(eta(3) * kRadToDeg);
        break;
      case CriterionQuantity::rms_pitch_deg:
        out[w] = std::norm(eta(4) * kRadToDeg);
        break;
      case CriterionQuantity::rms_vertical_acceleration_g:
      case CriterionQuantity::rms_lateral_acceleration_g: {
        const engine::PointMotion m = engine::point_motion(eta, sc.encounter_frequency[w], p);
        const int c = k.quantity == CriterionQuantity::rms_vertical_acceleration_g ? 2 : 1;
        out[w] = std::norm(m.acceleration(c) / gravity);
        break;
      }
      case CriterionQuantity::slamming_probability:
      case CriterionQuantity::deck_wetness_probability:
      case CriterionQuantity::slamming_per_hour:
      case CriterionQuantity::deck_wetness_per_hour: {
        engine::IncidentWave wave;
        wave.wave_frequency = sc.wave_frequency[w];
        wave.wavenumber = kw;
        wave.kx = -kw * std::cos(mu);  // P-frame wave-number vector -k (cos mu, sin mu)
        wave.ky = -kw * std::sin(mu);
        wave.encounter_frequency = sc.encounter_frequency[w];
        out[w] = std::norm(engine::relative_motion(eta, wave, p));
        break;
      }
    }
  }
  return out;
}

}  // namespace

double slamming_probability(double draft, double threshold_velocity, double m0r, double m2r) {
  return std::exp(-draft * draft / (2.0 * m0r) - threshold_velocity * threshold_velocity / (2.0 * m2r));
}

double deck_wetness_probability(double freeboard, double m0r) {
  return std::exp(-freeboard * freeboard / (2.0 * m0r));
}

OperabilityResult evaluate_operability(const StoreReader& store, const std::string& store_path,
                                       const Criteria& criteria, const OperabilityRequest& request) {
  const StoreSpec& spec = store.spec();
  const engine::ConditionGrid grid = spec.grid();
  OperabilityResult result;
  std::size_t usable = 0;
  for (std::size_t h = 0; h < grid.hulls(); ++h) {
    const HullInfo& hull = spec.hulls[h];
    const double lpp = attribute(hull, "Lpp", store_path);
    const double origin = attribute(hull, "origin_from_fp", store_path);
    const double beam = attribute(hull, "beam", store_path), draft = attribute(hull, "draft", store_path);
    // The criteria's points in metres for this hull.
    std::vector<CriterionPoint> resolved;
    std::vector<CriteriaPoint> points;
    for (const Criterion& k : criteria.criteria) {
      resolved.push_back(resolve_point(criteria, k, hull, lpp, beam, draft, origin));
      const CriteriaPoint& p = resolved.back().input;
      const bool slam = k.quantity == CriterionQuantity::slamming_probability ||
                        k.quantity == CriterionQuantity::slamming_per_hour;
      const bool wet = k.quantity == CriterionQuantity::deck_wetness_probability ||
                       k.quantity == CriterionQuantity::deck_wetness_per_hour;
      if (slam && !(p.z < 0.0))
        throw ConfigError(criteria.file + ": point \"" + p.name + "\" (z = " + std::to_string(p.z) +
                          " m for hull '" + hull.name +
                          "') is used for slamming: expected a keel point below the waterline (z < 0)");
      if (wet && !(p.z > 0.0))
        throw ConfigError(criteria.file + ": point \"" + p.name + "\" (z = " + std::to_string(p.z) +
                          " m for hull '" + hull.name +
                          "') is used for deck wetness: expected a deck point above the waterline (z > 0)");
      points.push_back(p);
    }
    const double g = spec.gravity;
    for (std::size_t f = 0; f < grid.froude_numbers(); ++f) {
      for (std::size_t s = 0; s < grid.steepnesses(); ++s) {
        std::vector<StoredCondition> conds;
        std::vector<double> valid_headings;
        std::vector<std::size_t> valid_index;
        for (std::size_t m = 0; m < grid.headings(); ++m) {
          StoredCondition sc = store.condition(grid.id({h, m, f, s}));
          if (sc.done && static_cast<int>(sc.status) > 0) {
            valid_headings.push_back(spec.headings_deg[m]);
            valid_index.push_back(conds.size());
          } else {
            valid_index.push_back(std::numeric_limits<std::size_t>::max());
          }
          conds.push_back(std::move(sc));
        }
        const double speed = spec.froude_numbers[f] * std::sqrt(g * lpp);
        for (std::size_t m = 0; m < grid.headings(); ++m) {
          OperabilityRow row{h, m, f, s, speed, {}, 0.0, -1, {}};
          const auto dirs =
              engine::spreading_directions(spec.headings_deg[m], valid_headings, request.spreading);
          if (dirs.empty()) {
            row.index = std::nan("");
            row.note = request.spreading == 0.0 ? "condition not computed or failed"
                                                : "fewer than two valid headings within 90 deg";
            result.rows.push_back(std::move(row));
            continue;
          }
          ++usable;
          // |H|^2 per criterion and direction (independent of the sea state).
          std::vector<std::vector<engine::DirectionalTransfer>> transfers(criteria.criteria.size());
          std::size_t dropped = 0;
          for (std::size_t c = 0; c < criteria.criteria.size(); ++c) {
            const Criterion& k = criteria.criteria[c];
            for (const engine::WaveDirection& d : dirs) {
              std::size_t mi = 0;
              while (spec.headings_deg[mi] != d.source_heading_deg) ++mi;
              const StoredCondition& sc = conds[mi];
              engine::DirectionalTransfer t{sc.wave_frequency,
                                            transfer_squared(sc, k, resolved[c], d.mirrored, g),
                                            d.direction_deg, d.weight};
              dropped = std::max(dropped, engine::drop_missing(t));
              transfers[c].push_back(std::move(t));
            }
          }
          if (dropped > 0)
            row.note = std::to_string(dropped) +
                       " wavelength(s) not computed (|omega_e| too small), interpolated across";
          double worst = -1.0;
          for (std::size_t q = 0; q < request.seas.size(); ++q) {
            std::vector<CriterionValue> values;
            bool all = true;
            for (std::size_t c = 0; c < criteria.criteria.size(); ++c) {
              const Criterion& k = criteria.criteria[c];
              const engine::ResponseMoments mom =
                  engine::response_moments(transfers[c], request.seas[q], speed, g);
              CriterionValue v{0.0, false, mom.m0, mom.m2e};
              // Up-crossings of the relative motion per hour: 3600 / (2 pi sqrt(m0 / m2))
              // (docs/theory/operability.md §4).
              const double per_hour = 3600.0 / (2.0 * std::numbers::pi * std::sqrt(mom.m0 / mom.m2e));
              const double vth = k.threshold_velocity >= 0.0 ? k.threshold_velocity
                                                             : kOchiThresholdCoefficient * std::sqrt(g * lpp);
              switch (k.quantity) {
                case CriterionQuantity::slamming_probability:
                  v.value = slamming_probability(-points[c].z, vth, mom.m0, mom.m2e);
                  break;
                case CriterionQuantity::slamming_per_hour:
                  v.value = per_hour * slamming_probability(-points[c].z, vth, mom.m0, mom.m2e);
                  break;
                case CriterionQuantity::deck_wetness_probability:
                  v.value = deck_wetness_probability(points[c].z, mom.m0);
                  break;
                case CriterionQuantity::deck_wetness_per_hour:
                  v.value = per_hour * deck_wetness_probability(points[c].z, mom.m0);
                  break;
                default:
                  v.value = std::sqrt(mom.m0);
              }
              v.pass = v.value <= k.limit;  // NaN fails
              all = all && v.pass;
              const double ratio = v.value / k.limit;
              if (std::isnan(ratio) || ratio > worst) {
                worst = std::isnan(ratio) ? std::numeric_limits<double>::infinity() : ratio;
                row.limiting = static_cast<int>(c);
              }
              values.push_back(v);
            }
            if (all) row.index += request.weights[q];
            row.values.push_back(std::move(values));
          }
          row.index = std::min(row.index, 1.0);  // the weights sum to 1 up to rounding
          result.rows.push_back(std::move(row));
        }
      }
    }
  }
  if (usable == 0)
    throw ConfigError(store_path +
                      ": no condition holds valid data for the operability evaluation (every condition "
                      "is pending or failed" +
                      std::string(request.spreading > 0 ? ", or too few headings for spreading" : "") + ")");
  return result;
}

}  // namespace seasweep::io
