#pragma once
// Seakeeping criteria from a TOML file (docs/user-guide.md "Operability", docs/theory/operability.md):
// points in the hull's frame and limits on RMS motions, accelerations and slamming or deck-wetness
// probabilities in the style of NORDFORSK 1987 and NATO STANAG 4154 (samples in configs/criteria/).
#include <string>
#include <vector>

namespace seasweep::io {

// A point in the hull file's frame: x aft of the FP, y to starboard, z up from the waterline. Each
// coordinate is in metres or, so that one file fits several hulls, a multiple of the hull's Lpp
// (x), beam (y) or draft (z).
struct CriteriaPoint {
  enum class Scale { metres, hull };  // hull: x / Lpp, y / beam, z / draft
  std::string name;
  double x_from_fp = 0.0, y = 0.0, z = 0.0;
  Scale x_scale = Scale::metres, y_scale = Scale::metres, z_scale = Scale::metres;
  // The point in metres for a hull.
  CriteriaPoint resolved(double lpp, double beam, double draft) const;
};

enum class CriterionQuantity {
  rms_roll_deg,
  rms_pitch_deg,
  rms_vertical_acceleration_g,
  rms_lateral_acceleration_g,
  slamming_probability,      // per encounter; the point is on the keel (draft -z)
  deck_wetness_probability,  // per encounter; the point is on the deck edge (freeboard z)
  slamming_per_hour,         // the probability times the relative motion's up-crossings per hour
  deck_wetness_per_hour,
};

// The key spelling of a quantity (as in the TOML file and the CSV).
std::string quantity_name(CriterionQuantity q);

struct Criterion {
  CriterionQuantity quantity = CriterionQuantity::rms_roll_deg;
  double limit = 0.0;
  std::string point;    // the point's name; empty for roll and pitch
  bool stored = false;  // `point` names a point of the store ([[points]] of the sweep), not of the file
  double threshold_velocity = -1.0;  // slamming, m/s at full scale; < 0: Ochi's 0.093 sqrt(g Lpp)
  std::string label() const;         // e.g. "slamming_probability@bow_keel"
};

struct Criteria {
  std::string file;
  std::string name;    // the store group operability/<name>
  std::string source;  // where the limits come from
  std::vector<CriteriaPoint> points;
  std::vector<Criterion> criteria;
};

// Reads and validates a criteria file; every problem is a ConfigError naming the file, line and key.
Criteria load_criteria(const std::string& path);
Criteria parse_criteria(const std::string& text, const std::string& file);

}  // namespace seasweep::io
