#include "engine/hull/hull.hpp"

#include <cmath>

#include "engine/errors.hpp"
#include "engine/hull/section_shape.hpp"

namespace seasweep::engine {
namespace {

std::string station_label(std::size_t i, const Station& s) {
  return "station " + std::to_string(i + 1) + " (x = " + std::to_string(s.x_from_fp) + " m from FP)";
}

void require_positive(const std::string& field, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw ModelError(field, "must be a positive number, found " + std::to_string(v));
}

}  // namespace

Hull::Hull(std::string name, double lpp, double beam, std::vector<Station> stations, double water_density,
           double gravity)
    : name_(std::move(name)),
      lpp_(lpp),
      beam_(beam),
      stations_(std::move(stations)),
      water_density_(water_density),
      gravity_(gravity) {
  require_positive("lpp", lpp_);
  require_positive("beam", beam_);
  require_positive("water_density", water_density_);
  require_positive("gravity", gravity_);
  const std::size_t n = stations_.size();
  if (n < 3) throw ModelError("stations", "a hull needs at least 3 stations, found " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Station& s = stations_[i];
    if (!std::isfinite(s.x_from_fp))
      throw ModelError("stations", station_label(i, s) + " has a non-finite position");
    if (i > 0 && !(s.x_from_fp > stations_[i - 1].x_from_fp)) {
      throw ModelError("stations", station_label(i, s) + " does not lie aft of " +
                                       station_label(i - 1, stations_[i - 1]) +
                                       "; stations must be strictly increasing from fore to aft");
    }
    const bool extreme = (i == 0 || i == n - 1);
    if (extreme && !s.offsets.empty()) {
      throw ModelError(
          "stations",
          station_label(i, s) + " is an extreme station and carries no offsets (zero area, manual III-A.1)");
    }
    if (!extreme) {
      if (s.offsets.empty()) throw ModelError("stations", station_label(i, s) + " has no offsets");
      try {
        validate_contour(s.offsets, s.kind);
      } catch (const ModelError& e) {
        throw ModelError("offsets", station_label(i, s) + ": " + e.detail());
      }
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    strips_.push_back({i, 0.5 * (stations_[i - 1].x_from_fp + stations_[i].x_from_fp),
                       0.5 * (stations_[i].x_from_fp + stations_[i + 1].x_from_fp)});
  }
}

std::vector<double> Hull::cuts_from_fp() const {
  std::vector<double> cuts;
  for (std::size_t i = 0; i + 1 < strips_.size(); ++i) cuts.push_back(strips_[i].end_from_fp);
  return cuts;
}

Hull Hull::with_water_density(double water_density) const {
  return Hull(name_, lpp_, beam_, stations_, water_density, gravity_).with_strip_ends(strip_ends_);
}

Hull Hull::with_strip_ends(StripEnds ends) const {
  Hull h = *this;
  h.strip_ends_ = ends;
  const bool extend = ends == StripEnds::extreme_stations;
  h.strips_.front().begin_from_fp =
      extend ? stations_.front().x_from_fp : 0.5 * (stations_[0].x_from_fp + stations_[1].x_from_fp);
  const std::size_t n = stations_.size();
  h.strips_.back().end_from_fp =
      extend ? stations_.back().x_from_fp : 0.5 * (stations_[n - 2].x_from_fp + stations_[n - 1].x_from_fp);
  return h;
}

}  // namespace seasweep::engine
