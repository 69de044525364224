#include "engine/statistics/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace seasweep::engine {
namespace {

constexpr double kStepsPerPeak = 400.0;  // irregular_sea.py STEPS_PER_PEAK
constexpr std::size_t kMinGridPoints = 2001;
constexpr int kSimpsonIntervals = 40000;  // per half of the normalisation integral: error << 1e-12
constexpr double kSameHeadingDeg = 1e-8;  // np.isclose of two headings in degrees

double pm_shape(double x) {
  return x > 0.0 ? 5.0 * std::pow(x, -5.0) * std::exp(-1.25 * std::pow(x, -4.0)) : 0.0;
}

double peak_enhancement(double x, double gamma) {
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  return std::pow(gamma, std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma)));
}

template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

double trapz(const std::vector<double>& y, const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) s += 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
  return s;
}

// np.interp: linear between the (ascending) nodes, held at the end values outside them; the grid
// never leaves the nodes' range, so "0 outside" is the caller's grid.
double interp(double x, const std::vector<double>& xs, const std::vector<double>& ys) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

double spreading(double theta_deg, double s) {
  const double t = theta_deg * std::numbers::pi / 180.0;
  return std::abs(t) <= std::numbers::pi / 2 + 1e-12 ? std::pow(std::abs(std::cos(t)), 2.0 * s) : 0.0;
}

}  // namespace

double jonswap_normalisation(double gamma) {
  // Every response of a sweep asks for the same gamma: keep the last one (per thread, engine code is
  // called from the sweep's threads).
  thread_local double last_gamma = std::nan(""), last_value = std::nan("");
  if (gamma == last_gamma) return last_value;
  const auto f = [gamma](double x) { return pm_shape(x) * peak_enhancement(x, gamma); };
  // x in (0, 1] directly; [1, inf) with x = 1/t, dx = dt/t^2 (the integrand is smooth in t).
  const double lo = simpson(f, 0.0, 1.0, kSimpsonIntervals);
  const double hi =
      simpson([&](double t) { return t > 0.0 ? f(1.0 / t) / (t * t) : 0.0; }, 0.0, 1.0, kSimpsonIntervals);
  last_gamma = gamma;
  last_value = lo + hi;
  return last_value;
}

double wave_spectrum(const SeaState& sea, double omega) {
  const double wp = 2.0 * std::numbers::pi / sea.tp;
  const double x = omega / wp;
  double shape = pm_shape(x);
  if (sea.kind == SpectrumKind::jonswap)
    shape *= peak_enhancement(x, sea.gamma) / jonswap_normalisation(sea.gamma);
  return sea.hs * sea.hs / 16.0 * shape / wp;
}

std::vector<double> integration_grid(std::vector<double> omega, double tp) {
  std::sort(omega.begin(), omega.end());
  const double lo = omega.front(), hi = omega.back();
  const auto n = std::max<std::size_t>(
      kMinGridPoints,
      static_cast<std::size_t>(std::ceil((hi - lo) * tp / (2.0 * std::numbers::pi) * kStepsPerPeak)) + 1);
  std::vector<double> grid(omega);
  for (std::size_t i = 0; i < n; ++i)
    grid.push_back(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1));
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

double ResponseMoments::significant_amplitude() const { return 2.0 * std::sqrt(m0); }

ResponseMoments response_moments(const std::vector<DirectionalTransfer>& dirs, const SeaState& sea,
                                 double speed, double gravity) {
  const double norm = sea.kind == SpectrumKind::jonswap ? jonswap_normalisation(sea.gamma) : 1.0;
  const double wp = 2.0 * std::numbers::pi / sea.tp;
  ResponseMoments out;
  for (const DirectionalTransfer& d : dirs) {
    if (d.omega.size() < 2) continue;  // no frequency range: no energy
    std::vector<std::size_t> order(d.omega.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return d.omega[a] < d.omega[b]; });
    std::vector<double> w(order.size()), r(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) w[i] = d.omega[order[i]], r[i] = d.rao2[order[i]];
    const std::vector<double> grid = integration_grid(d.omega, sea.tp);
    const double c = std::cos(d.heading_deg * std::numbers::pi / 180.0);
    std::vector<double> sr(grid.size()), sr2(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const double x = grid[i] / wp;
      double shape = pm_shape(x);
      if (sea.kind == SpectrumKind::jonswap) shape *= peak_enhancement(x, sea.gamma) / norm;
      sr[i] = interp(grid[i], w, r) * sea.hs * sea.hs / 16.0 * shape / wp;
      const double we = grid[i] - grid[i] * grid[i] * speed * c / gravity;
      sr2[i] = we * we * sr[i];
    }
    out.m0 += d.weight * trapz(sr, grid);
    out.m2e += d.weight * trapz(sr2, grid);
  }
  return out;
}

std::size_t drop_missing(DirectionalTransfer& t) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < t.omega.size(); ++i) {
    if (std::isfinite(t.omega[i]) && std::isfinite(t.rao2[i])) {
      t.omega[kept] = t.omega[i];
      t.rao2[kept] = t.rao2[i];
      ++kept;
    }
  }
  const std::size_t dropped = t.omega.size() - kept;
  t.omega.resize(kept);
  t.rao2.resize(kept);
  return dropped;
}

std::vector<WaveDirection> spreading_directions(double mean_deg, const std::vector<double>& headings_deg,
                                                double s) {
  std::vector<WaveDirection> all;
  if (s == 0.0) {
    for (double h : headings_deg)
      if (std::abs(h - mean_deg) < kSameHeadingDeg) return {{mean_deg, h, false, 1.0}};
    return {};
  }
  for (double h : headings_deg) all.push_back({std::fmod(std::fmod(h, 360.0) + 360.0, 360.0), h, false, 0.0});
  for (double h : headings_deg) {
    const double mirror = std::fmod(std::fmod(360.0 - h, 360.0) + 360.0, 360.0);
    const bool have = std::any_of(all.begin(), all.end(), [&](const WaveDirection& d) {
      return std::abs(d.direction_deg - mirror) < kSameHeadingDeg;
    });
    if (!have) all.push_back({mirror, h, true, 0.0});
  }
  std::vector<std::pair<double, WaveDirection>> inside;
  for (const WaveDirection& d : all) {
    double theta = std::fmod(d.direction_deg - mean_deg + 180.0, 360.0);
    if (theta < 0) theta += 360.0;
    theta -= 180.0;
    if (std::abs(theta) <= 90.0 + 1e-9) inside.emplace_back(theta, d);
  }
  std::stable_sort(inside.begin(), inside.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (inside.size() < 2) return {};
  const std::size_t n = inside.size();
  double total = 0.0;
  std::vector<WaveDirection> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i > 0 ? inside[i].first - inside[i - 1].first : inside[1].first - inside[0].first;
    const double right =
        i + 1 < n ? inside[i + 1].first - inside[i].first : inside[n - 1].first - inside[n - 2].first;
    const double cell = (i == 0 ? left : i + 1 == n ? right : left + right) / 2.0;
    WaveDirection d = inside[i].second;
    d.weight = spreading(inside[i].first, s) * cell;
    total += d.weight;
    out.push_back(d);
  }
  if (total <= 0.0) return {};
  for (WaveDirection& d : out) d.weight /= total;
  return out;
}

}  // namespace seasweep::engine
