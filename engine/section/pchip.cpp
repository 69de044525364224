#include "engine/section/pchip.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

double end_slope(double h0, double h1, double del0, double del1) {
  // Fritsch-Carlson end condition: three-point estimate, kept monotone.
  double d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (d * del0 <= 0.0) return 0.0;
  if (del0 * del1 < 0.0 && std::abs(d) > std::abs(3.0 * del0)) d = 3.0 * del0;
  return d;
}

}  // namespace

std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n) throw ModelError("pchip", "needs at least 2 nodes and one value per node");
  std::vector<double> h(n - 1), del(n - 1), d(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    if (!(h[i] > 0.0)) throw ModelError("pchip", "nodes must be strictly increasing");
    del[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) return {del[0], del[0]};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (del[i - 1] * del[i] > 0.0) {
      const double w1 = 2.0 * h[i] + h[i - 1];
      const double w2 = h[i] + 2.0 * h[i - 1];
      d[i] = (w1 + w2) / (w1 / del[i - 1] + w2 / del[i]);
    }
  }
  d[0] = end_slope(h[0], h[1], del[0], del[1]);
  d[n - 1] = end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  return d;
}

std::vector<double> parabolic_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n)
    throw ModelError("parabolic slopes", "needs at least 2 nodes and one value per node");
  std::vector<double> h(n - 1), del(n - 1), d(n);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    if (!(h[i] > 0.0)) throw ModelError("parabolic slopes", "nodes must be strictly increasing");
    del[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) return {del[0], del[0]};
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (h[i] * del[i - 1] + h[i - 1] * del[i]) / (h[i - 1] + h[i]);
  d[0] = ((2.0 * h[0] + h[1]) * del[0] - h[0] * del[1]) / (h[0] + h[1]);
  d[n - 1] = ((2.0 * h[n - 2] + h[n - 3]) * del[n - 2] - h[n - 2] * del[n - 3]) / (h[n - 2] + h[n - 3]);
  return d;
}

std::size_t pchip_interval(const std::vector<double>& x, double t) {
  const auto it = std::upper_bound(x.begin(), x.end(), t);
  const std::size_t i = it == x.begin() ? 0 : static_cast<std::size_t>(it - x.begin()) - 1;
  return std::min(i, x.size() - 2);
}

std::array<double, 4> hermite_weights(double x0, double x1, double t) {
  const double h = x1 - x0;
  const double s = (t - x0) / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, -2.0 * s3 + 3.0 * s2, h * (s3 - 2.0 * s2 + s), h * (s3 - s2)};
}

double pchip(const std::vector<double>& x, const std::vector<double>& y, double t) {
  const std::vector<double> d = pchip_slopes(x, y);
  t = std::clamp(t, x.front(), x.back());
  const std::size_t i = pchip_interval(x, t);
  const auto w = hermite_weights(x[i], x[i + 1], t);
  return w[0] * y[i] + w[1] * y[i + 1] + w[2] * d[i] + w[3] * d[i + 1];
}

}  // namespace seasweep::engine
