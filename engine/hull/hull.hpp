#pragma once
// The ship's geometry: stations, their offset contours, and the strips strip theory integrates over.
#include <string>
#include <vector>

#include "engine/hull/geometry.hpp"

namespace seasweep::engine {

// Seawater at 15 degC (ITTC 7.5-02-01-03); fresh water is 999.1.
inline constexpr double kSeawaterDensity = 1025.0;
// Standard gravity (CGPM 1901).
inline constexpr double kStandardGravity = 9.80665;

struct Station {
  double x_from_fp = 0.0;  // m, positive aft of the forward perpendicular
  HalfContour offsets;     // starboard half-contour; empty for the two extreme stations
  SectionKind kind = SectionKind::surface_piercing;
  friend bool operator==(const Station&, const Station&) = default;
};

// One strip: the interior station it belongs to and the x range (from the FP) it covers. The
// hull is a set of uniform cylinders, one per strip (manual III-A.1), so a longitudinal integral
// of a sectional quantity s times x^n is s times the exact integral of x^n over the strip.
struct Strip {
  std::size_t station = 0;
  double begin_from_fp = 0.0;  // m, forward end
  double end_from_fp = 0.0;    // m, aft end
  double length() const { return end_from_fp - begin_from_fp; }
  // Integrals of x and x^2 over the strip, x measured aft from `origin_from_fp`.
  double first_moment(double origin_from_fp) const {
    const double b = begin_from_fp - origin_from_fp, e = end_from_fp - origin_from_fp;
    return 0.5 * (e * e - b * b);
  }
  double second_moment(double origin_from_fp) const {
    const double b = begin_from_fp - origin_from_fp, e = end_from_fp - origin_from_fp;
    return (e * e * e - b * b * b) / 3.0;
  }
  friend bool operator==(const Strip&, const Strip&) = default;
};

// How far the end strips reach (docs/theory/hull.md §1.1). `midpoints` (SMP's layout, the
// default): every strip reaches halfway to each neighbour, so the half-spacings next to the extreme
// stations are left out and a sectional quantity that does not vanish at the ends (the sway and roll
// added mass and exciting force of a hull with draft at its ends) integrates at first order in the
// spacing. `extreme_stations`: the first and the last strip reach the extreme stations, which makes
// that error second order; the interior strips and the load cuts are unchanged.
enum class StripEnds { midpoints, extreme_stations };

class Hull {
 public:
  // Validates the stations (at least 3, x strictly increasing, offsets on every interior
  // station and on neither extreme one, each contour valid for its kind) and throws
  // ModelError naming the station (1-based, in input order) otherwise.
  Hull(std::string name, double lpp, double beam, std::vector<Station> stations,
       double water_density = kSeawaterDensity, double gravity = kStandardGravity);

  const std::string& name() const { return name_; }
  double lpp() const { return lpp_; }
  double beam() const { return beam_; }  // m, midship beam as given (used for normalisation)
  double water_density() const { return water_density_; }
  double gravity() const { return gravity_; }
  const std::vector<Station>& stations() const { return stations_; }

  // Strips of the interior stations, fore to aft. Rule (the manual's Appendix B is missing;
  // docs/theory/hull.md): an interior station's strip reaches halfway to each neighbour, and
  // the extreme stations carry none.
  const std::vector<Strip>& strips() const { return strips_; }

  StripEnds strip_ends() const { return strip_ends_; }
  // The same hull with the end strips laid out by `ends`.
  Hull with_strip_ends(StripEnds ends) const;

  // The NST - 3 load cuts: the ends shared by neighbouring strips, fore to aft (m from the FP).
  std::vector<double> cuts_from_fp() const;

  // The same hull in water of another density (kg/m^3).
  Hull with_water_density(double water_density) const;

  friend bool operator==(const Hull&, const Hull&) = default;

 private:
  std::string name_;
  double lpp_;
  double beam_;
  std::vector<Station> stations_;
  double water_density_;
  double gravity_;
  StripEnds strip_ends_ = StripEnds::midpoints;
  std::vector<Strip> strips_;
};

}  // namespace seasweep::engine
