#include "engine/section/section_coefficients.hpp"

namespace seasweep::engine {

SectionCoefficients shift_roll_axis(const SectionCoefficients& c, double z) {
  // docs/theory/frank-close-fit.md §5: n4' = n4 + z n2 for roll about (0, z).
  SectionCoefficients out = c;
  out.a24 = c.a24 + z * c.a22;
  out.a42 = c.a42 + z * c.a22;
  out.a44 = c.a44 + z * (c.a24 + c.a42) + z * z * c.a22;
  out.b24 = c.b24 + z * c.b22;
  out.b42 = c.b42 + z * c.b22;
  out.b44 = c.b44 + z * (c.b24 + c.b42) + z * z * c.b22;
  return out;
}

}  // namespace seasweep::engine
