#pragma once
// The operability polar diagram (docs/user-guide.md "Operability"): one ring per speed (inner: the
// lowest), one sector per heading (head seas up, waves from starboard on the right, the port half
// mirrored), each cell coloured by its operability index and labelled with the limiting criterion.
#include <string>
#include <vector>

namespace seasweep::io {

struct OperabilityPolar {
  std::string title, subtitle;
  std::vector<double> headings_deg;        // stored (starboard) headings, 0..180
  std::vector<std::string> ring_labels;    // per speed, inner to outer
  std::vector<std::vector<double>> index;  // [heading][speed]; NaN: not evaluated
  std::vector<std::vector<int>> limiting;  // [heading][speed]: 1-based criterion number, 0 none
  std::vector<std::string> criteria;       // legend lines, numbered from 1
  bool mirror = true;                      // draw the port half as the image of the starboard one
};

std::string operability_polar_svg(const OperabilityPolar& plot);

}  // namespace seasweep::io
