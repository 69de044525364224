#pragma once
// Hulls built in code for tests: Journee's Wigley formula at any resolution.
#include <cmath>
#include <string>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/hull/mass.hpp"

namespace seasweep::test {

struct WigleyParticulars {
  double alpha = 1.0;  // 1 for Wigley I and II, 0 for III and IV
  double lpp = 3.0;
  double beam = 0.3;
  double draft = 0.1875;
};

// Journee (1992): 2y/B = (1 - z^2)(1 - x^2)(1 + 0.2 x^2) + alpha z^2 (1 - z^8)(1 - x^2)^4,
// x = 2 x'/L from midship, z = depth / d.
inline double wigley_half_breadth(const WigleyParticulars& w, double xi, double zeta) {
  const double a = 1.0 - xi * xi;
  return 0.5 * w.beam *
         ((1.0 - zeta * zeta) * a * (1.0 + 0.2 * xi * xi) +
          w.alpha * zeta * zeta * (1.0 - std::pow(zeta, 8)) * std::pow(a, 4));
}

inline engine::Hull wigley_hull(const WigleyParticulars& w, int stations, int offsets,
                                double density = 999.1) {
  std::vector<engine::Station> st;
  for (int i = 0; i < stations; ++i) {
    engine::Station s;
    s.x_from_fp = w.lpp * i / (stations - 1);
    if (i > 0 && i < stations - 1) {
      const double xi = 1.0 - 2.0 * s.x_from_fp / w.lpp;
      for (int j = 0; j < offsets; ++j) {
        const double zeta = static_cast<double>(j) / (offsets - 1);
        s.offsets.push_back({j == offsets - 1 ? 0.0 : wigley_half_breadth(w, xi, zeta), -zeta * w.draft});
      }
    }
    st.push_back(s);
  }
  return engine::Hull("wigley", w.lpp, w.beam, st, density);
}

// The exact displaced volume of the formula: L B d [ (2/3) c1 + alpha (8/33) c2 ], with
// c1 = mean of (1 - x^2)(1 + 0.2 x^2) = 104/150 and c2 = mean of (1 - x^2)^4 = 128/315.
inline double wigley_exact_volume(const WigleyParticulars& w) {
  return w.lpp * w.beam * w.draft * (2.0 / 3.0 * 104.0 / 150.0 + w.alpha * 8.0 / 33.0 * 128.0 / 315.0);
}

}  // namespace seasweep::test
